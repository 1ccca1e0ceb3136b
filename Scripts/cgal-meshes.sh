#!/usr/bin/env bash
# Scripts/cgal-meshes.sh DIR: CGAL's real meshes (data/meshes/*.off of Debian's
# libcgal-demo) unpacked into DIR, not installed; the tests' and the
# benchmark's real meshes. Does nothing when DIR already has them.
set -euo pipefail
meshes=${1:?usage: Scripts/cgal-meshes.sh DIR}
if [ ! -f "$meshes/refined_elephant.off" ]; then
  echo "cgal-meshes: unpacking CGAL's meshes (libcgal-demo) into $meshes"
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  mkdir -p "$meshes"
  (cd "$work" && apt-get download -q libcgal-demo >/dev/null)
  dpkg -x "$work"/libcgal-demo_*.deb "$work/unpacked"
  tar xzf "$work/unpacked/usr/share/doc/libcgal-dev/data.tar.gz" -C "$meshes" \
    --strip-components=2 --wildcards 'data/meshes/*.off'
fi
# CGAL 6.0 (Debian 13) ships CGAL 5.5's polygon_mesh.off, byte for byte, as
# building.off; the tests and the benchmark's tables keep the one name.
if [ ! -e "$meshes/polygon_mesh.off" ] && [ -f "$meshes/building.off" ]; then
  ln -s building.off "$meshes/polygon_mesh.off"
fi
