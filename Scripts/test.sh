#!/usr/bin/env bash
# Scripts/test.sh [BUILD_DIR]: set up a fresh machine, build, and run the whole
# test suite (unit, render and ParaView tests) under CTest. No display needed:
# the suite starts its own Xvfb. With CI set (CI=true in CI), a test whose tool
# is missing fails the configure (LOCALILLUMINATION_REQUIRE_ALL_TESTS) instead
# of being left out.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
require_all=OFF
[ -z "${CI:-}" ] || require_all=ON
"$here/Scripts/setup.sh" "$build" -DLOCALILLUMINATION_REQUIRE_ALL_TESTS=$require_all
ctest --test-dir "$build" -j"$(nproc)" --output-on-failure --timeout 600
