#!/usr/bin/env bash
# Scripts/test.sh [BUILD_DIR]: set up a fresh machine, build, and run the whole
# test suite (unit, render and ParaView tests) under CTest. No display needed:
# the suite starts its own Xvfb.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
"$here/Scripts/setup.sh" "$build"
ctest --test-dir "$build" -j"$(nproc)" --output-on-failure --timeout 600
