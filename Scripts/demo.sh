#!/usr/bin/env bash
# Scripts/demo.sh [OUTPUT.png]: set up a fresh machine, build, and render the
# demo scene to a PNG (default: ./demo.png), printing its path.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build"
output=$(realpath -m "${1:-demo.png}")
"$here/Scripts/setup.sh" "$build"
xvfb-run -a -s "-screen 0 1920x1080x24" "$build/Testing/Demo/LocalIlluminationDemo" "$output"
