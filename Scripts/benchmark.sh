#!/usr/bin/env bash
# Scripts/benchmark.sh [BUILD_DIR]: set up a fresh machine, build, and run the
# surface-normals benchmark (ours against VTK, VTK-m, Open3D and a plain loop).
# Writes Testing/Benchmarks/SurfaceNormals.{md,csv,png}. About 10 minutes on 2
# cores; run it on an otherwise idle machine. BUILD_DIR defaults to ./build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}

# Open3D is an optional peer (the benchmark builds without it); install it
# before configuring so CMake finds it.
if ! dpkg-query -W -f='${Status}' libopen3d-dev 2>/dev/null | grep -q "install ok installed"; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "benchmark: installing libopen3d-dev (optional peer)"
  { $sudo apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
      libopen3d-dev >/dev/null; } || echo "benchmark: libopen3d-dev unavailable, Open3D skipped"
fi
"$here/Scripts/setup.sh" "$build"

out="$here/Testing/Benchmarks/SurfaceNormals"
"$build/Testing/Benchmarks/BenchSurfaceNormals" --out "$out" \
  --bunny "$here/Data/Meshes/bunny.vtk" --command "bash Scripts/benchmark.sh"
# Debian's python3 (python3-matplotlib from setup.sh), not a python3 on PATH.
/usr/bin/python3 "$here/Testing/Benchmarks/PlotSurfaceNormals.py" "$out.csv" "$out.png"
echo "benchmark: $out.md, $out.csv, $out.png"
