#!/usr/bin/env bash
# Scripts/test.sh [--vtk-only] [BUILD_DIR]: set up a fresh machine (Debian 12
# or 13), build, and run the whole test suite (unit, render and ParaView
# tests) under CTest. No display needed: the suite starts its own Xvfb.
# --vtk-only: without ParaView, on Debian 12's VTK 9.1 (Scripts/setup.sh).
# With CI set (CI=true in CI), a test whose tool is missing fails the
# configure (LOCALILLUMINATION_REQUIRE_ALL_TESTS) instead of being left out.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
flags=()
if [ "${1:-}" = --vtk-only ]; then
  flags+=(--vtk-only)
  shift
fi
build=${1:-"$here/build"}
require_all=OFF
[ -z "${CI:-}" ] || require_all=ON
"$here/Scripts/setup.sh" "${flags[@]}" "$build" -DLOCALILLUMINATION_REQUIRE_ALL_TESTS=$require_all
ctest --test-dir "$build" -j"$(nproc)" --output-on-failure --timeout 600
