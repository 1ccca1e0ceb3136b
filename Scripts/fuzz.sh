#!/usr/bin/env bash
# Scripts/fuzz.sh [--time SECONDS | --runs N] [BUILD_DIR]: build the libFuzzer
# targets of Testing/Fuzz with Clang (coverage + ASan + UBSan on the project's
# code) and run each one, from the committed regressions and a corpus kept in
# BUILD_DIR/corpus/<target>. --time (default 20) bounds each target's run in
# seconds (CI: 20; the long run: `bash Scripts/fuzz.sh --time 300`, over
# 10^7 executions in all, most of them the core's fast targets); --runs
# gives each target N executions instead. Prints every target's execution
# count and their total; any finding stops the script
# with libFuzzer's report, and the crashing input is left in
# BUILD_DIR/findings/ (copy it to Testing/Fuzz/regressions/<target>/ once
# fixed). BUILD_DIR defaults to ./build-fuzz.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
. "$here/Scripts/paths.sh"
limit=(-max_total_time=20)
build=""
while [ $# -gt 0 ]; do
  case "$1" in
    --time) limit=(-max_total_time="$2"); shift 2 ;;
    --runs) limit=(-runs="$2"); shift 2 ;;
    *) build=$1; shift ;;
  esac
done
build=${build:-"$here/build-fuzz"}
command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing (Scripts/setup.sh installs clang)"; exit 1; }
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCALILLUMINATION_FUZZ=ON \
  -DLOCALILLUMINATION_BUILD_PLUGIN=OFF -DLOCALILLUMINATION_BUILD_BENCHMARKS=OFF \
  -DVTK_DIR="$(li_paraview_vtk_dir)" >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
targets=(FuzzPointNormals FuzzPhongShading FuzzReflectionField FuzzSurfaceNormals FuzzReflectionVectors)
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# VTK (uninstrumented) keeps singletons alive to exit; leaks are checked by
# Scripts/sanitize.sh on the unit tests instead.
export ASAN_OPTIONS=detect_leaks=0
total=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$corpus" "$findings"
  seeds=()
  [ -d "$here/Testing/Fuzz/regressions/$t" ] && seeds+=("$here/Testing/Fuzz/regressions/$t")
  log="$build/$t.log"
  if ! "$build/Testing/Fuzz/$t" "${limit[@]}" -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$corpus" "${seeds[@]}" >"$log" 2>&1; then
    tail -60 "$log"
    echo "fuzz: $t FOUND A PROBLEM; input in $findings/"
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz: $t: ${runs:-0} executions, no finding ($(ls "$corpus" | wc -l) corpus inputs)"
  total=$((total + ${runs:-0}))
done
echo "fuzz: $total executions in all, no finding"
