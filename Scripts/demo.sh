#!/usr/bin/env bash
# Scripts/demo.sh [--build BUILD_DIR] [OUTPUT.png]: set up a fresh machine
# (Debian 12 or 13), build (in BUILD_DIR, default ./build), and render the
# demo with pvbatch and the plugin: the Stanford bunny through Surface Normals,
# Reflection Vectors and a Phong Surface lit by the lecture's four light types,
# then with a mirror-reflection term in an HDR environment (the skybox).
# Writes OUTPUT.png (default ./demo.png) and OUTPUT-compare.png (ParaView's
# default lighting, the Phong Surface, and the reflecting Phong Surface side by
# side) and prints their paths.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
. "$here/Scripts/paths.sh"
build="$here/build"
if [ "${1:-}" = --build ]; then
  build=$(realpath -m "$2")
  shift 2
fi
output=$(realpath -m "${1:-demo.png}")
"$here/Scripts/setup.sh" "$build"
mkdir -p "$(dirname "$output")"
LOCALILLUMINATION_PLUGIN=$(li_plugin "$build") \
  xvfb-run -a -s "-screen 0 1920x1080x24" pvbatch "$here/Scripts/demo.py" "$output"
