#!/usr/bin/env bash
# Scripts/benchmark.sh [BUILD_DIR]: set up a fresh machine, build, run every
# benchmark (normals, reflection vectors, CPU Phong, rendering), each writing
# its table (and plot) into Testing/Benchmarks/, and write the one report
# Testing/Benchmarks/REPORT.md (targets, peers' ratios, time-against-error
# plots, machine). The surface-normals benchmark (ours against VTK, VTK-m,
# Open3D and a plain loop) takes about 5 minutes on 2 cores, the whole script
# about 10. Timings are only as good as the machine is idle. BUILD_DIR
# defaults to ./build.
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

# Reflection vectors and the CPU Phong twin against the memory floor: medians
# of re-executions (the filters reuse their output arrays), and the first
# execution, which allocates them, in its own column.
"$build/Testing/Benchmarks/BenchReflectionVectors" \
  --benchmark_out="$here/Testing/Benchmarks/ReflectionVectors.json" --benchmark_out_format=json
/usr/bin/python3 "$here/Testing/Benchmarks/BenchmarkTable.py" "$here/Testing/Benchmarks/ReflectionVectors.json" \
  "$here/Testing/Benchmarks/ReflectionVectors.md" "Reflection vectors and CPU Phong" "bash Scripts/benchmark.sh"

# The Phong mapper against VTK's default mapper (llvmpipe under Xvfb).
xvfb-run -a -s "-screen 0 1920x1080x24" "$build/Testing/Benchmarks/BenchPhongMapper" \
  --out "$here/Testing/Benchmarks/PhongMapper"
/usr/bin/python3 "$here/Testing/Benchmarks/PlotPhongMapper.py" "$here/Testing/Benchmarks/PhongMapper.csv" \
  "$here/Testing/Benchmarks/PhongMapper.png"
# What llvmpipe compiled for the 16-light frame (instructions, gathers, divisions).
bash "$here/Scripts/llvmpipe-jit.sh" "$build" >"$here/Testing/Benchmarks/PhongMapperJit.md" ||
  echo "(Scripts/llvmpipe-jit.sh needs Linux, x86-64, llvmpipe and objdump)" >"$here/Testing/Benchmarks/PhongMapperJit.md"
/usr/bin/python3 "$here/Testing/Benchmarks/Report.py" "$here/Testing/Benchmarks" "bash Scripts/benchmark.sh"
echo "benchmark: Testing/Benchmarks/REPORT.md (and {SurfaceNormals,ReflectionVectors,PhongMapper,PhongMapperJit}.md)"
