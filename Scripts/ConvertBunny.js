#!/usr/bin/env node
// Scripts/ConvertBunny.js [PACKAGE_DIR] [OUT]: converts the npm package `bunny`
// (the Stanford bunny as `positions` and `cells` arrays) into a legacy ASCII
// VTK PolyData file that VTK, ParaView and the benchmark read.
//
//   cd /tmp && npm pack bunny && tar xzf bunny-1.0.1.tgz   # gives /tmp/package
//   node Scripts/ConvertBunny.js /tmp/package Data/Meshes/bunny.vtk
//
// PACKAGE_DIR defaults to the `bunny` module Node can resolve; OUT to
// Data/Meshes/bunny.vtk beside this script. Output is deterministic.
'use strict';
const fs = require('fs');
const path = require('path');

const pkgDir = process.argv[2];
const out = process.argv[3] || path.join(__dirname, '..', 'Data', 'Meshes', 'bunny.vtk');
const bunny = require(pkgDir ? path.resolve(pkgDir) : 'bunny');
const version = pkgDir ? require(path.join(path.resolve(pkgDir), 'package.json')).version : '?';

const { positions, cells } = bunny;
for (const p of positions) {
  if (p.length !== 3 || !p.every(Number.isFinite)) throw new Error('bad position ' + p);
}
for (const c of cells) {
  if (c.length < 3 || !c.every((i) => Number.isInteger(i) && i >= 0 && i < positions.length)) {
    throw new Error('bad cell ' + c);
  }
}
const size = cells.reduce((s, c) => s + c.length + 1, 0);
const lines = [
  '# vtk DataFile Version 4.2',
  `Stanford bunny (Stanford 3D Scanning Repository) via npm package bunny ${version}`,
  'ASCII',
  'DATASET POLYDATA',
  `POINTS ${positions.length} float`,
  ...positions.map((p) => p.join(' ')),
  `POLYGONS ${cells.length} ${size}`,
  ...cells.map((c) => [c.length, ...c].join(' ')),
];
fs.writeFileSync(out, lines.join('\n') + '\n');
console.log(`${out}: ${positions.length} points, ${cells.length} cells`);
