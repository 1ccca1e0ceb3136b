#!/usr/bin/env bash
# Scripts/benchmark.sh [BUILD_DIR]: set up a fresh machine, build, run every
# benchmark (normals, reflection vectors, CPU Phong, rendering), each writing
# its table (and plot) into Testing/Benchmarks/, and write the one report
# Testing/Benchmarks/REPORT.md (targets, peers' ratios, time-against-error
# plots, machine). The surface-normals benchmark (ours against VTK, VTK-m,
# Open3D and a plain loop) takes about 5 minutes on 2 cores, its defaults
# section (CGAL's meshes, against an optimized VTK 9.1) a few more, the whole
# script about 15. Timings are only as good as the machine is idle. BUILD_DIR
# defaults to ./build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
. "$here/Scripts/paths.sh"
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

# The defaults section's peer and meshes (issue #13), before configuring so
# CMake finds them: Debian's optimized VTK 9.1 runtime (installs beside
# ParaView) and TBB's headers; libvtk9-dev's headers unpacked into the build
# tree (the package itself conflicts with paraview-dev). Each step is skipped
# when done; setup.sh unpacks CGAL's meshes.
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
missing=()
for p in libvtk9.1 libtbb-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "benchmark: installing ${missing[*]} (the optimized VTK 9.1 peer)"
  { $sudo apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
      "${missing[@]}" >/dev/null; } || echo "benchmark: ${missing[*]} unavailable, VTK 9.1 peer skipped"
fi
deps="$build/_deps"
mkdir -p "$deps"
if [ ! -f "$deps/libvtk9-dev/usr/include/vtk-9.1/vtkPolyDataNormals.h" ] &&
  dpkg-query -W -f='${Status}' libvtk9.1 2>/dev/null | grep -q "install ok installed"; then
  echo "benchmark: unpacking libvtk9-dev's headers into $deps/libvtk9-dev"
  version=$(dpkg-query -W -f='${Version}' libvtk9.1)
  { (cd "$deps" && rm -f libvtk9-dev_*.deb && apt-get download -q "libvtk9-dev=$version" 2>/dev/null) &&
    dpkg -x "$deps"/libvtk9-dev_*.deb "$deps/libvtk9-dev"; } ||
    echo "benchmark: libvtk9-dev unavailable, VTK 9.1 peer skipped"
fi
"$here/Scripts/setup.sh" "$build"
meshes="$build/_deps/cgal-meshes" # unpacked by setup.sh

out="$here/Testing/Benchmarks/SurfaceNormals"
# LI_BENCH_PREVIOUS=CSV: another build's SurfaceNormalsDefaults.csv from this
# session (its --defaults-only run), whose ratios the defaults section puts
# beside this build's (issue #23: a first execution no slower than before).
"$build/Testing/Benchmarks/BenchSurfaceNormals" --out "$out" \
  --bunny "$here/Data/Meshes/bunny.vtk" --meshes "$meshes" --command "bash Scripts/benchmark.sh" \
  ${LI_BENCH_PREVIOUS:+--previous "$LI_BENCH_PREVIOUS"}
# Debian's python3 (python3-matplotlib from setup.sh), not a python3 on PATH.
/usr/bin/python3 "$here/Testing/Benchmarks/PlotSurfaceNormals.py" "$out.csv" "$out.png"
echo "benchmark: $out.md, $out.csv, $out.png, ${out}Defaults.md, ${out}Defaults.csv"

# Reflection vectors and the CPU Phong twin against the memory floor: medians
# of re-executions (the filters reuse their output arrays), and the first
# execution, which allocates them, in its own column.
"$build/Testing/Benchmarks/BenchReflectionVectors" \
  --benchmark_out="$here/Testing/Benchmarks/ReflectionVectors.json" --benchmark_out_format=json
/usr/bin/python3 "$here/Testing/Benchmarks/BenchmarkTable.py" "$here/Testing/Benchmarks/ReflectionVectors.json" \
  "$here/Testing/Benchmarks/ReflectionVectors.md" "Reflection vectors and CPU Phong" "bash Scripts/benchmark.sh"

# The Phong mapper against VTK's default mapper (llvmpipe under Xvfb), and the
# mirror-reflection term's cost in one of the HDR environments. -noreset: the
# benchmark closes all its windows between sections, Xvfb resets when its
# last client leaves, and at this screen size the reset server refused the
# next section's window ("bad X server connection").
(cd "$here" && xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$build/Testing/Benchmarks/BenchPhongMapper" \
  --out "$here/Testing/Benchmarks/PhongMapper" --environment Data/Environments/city.exr)
/usr/bin/python3 "$here/Testing/Benchmarks/PlotPhongMapper.py" "$here/Testing/Benchmarks/PhongMapper.csv" \
  "$here/Testing/Benchmarks/PhongMapper.png"
# What llvmpipe compiled for the 16-light frame (instructions, gathers, divisions).
bash "$here/Scripts/llvmpipe-jit.sh" "$build" >"$here/Testing/Benchmarks/PhongMapperJit.md" ||
  echo "(Scripts/llvmpipe-jit.sh needs Linux, x86-64, llvmpipe and objdump)" >"$here/Testing/Benchmarks/PhongMapperJit.md"
# Surface Normals distributed without a Ghost Cells Generator (the seam
# exchange) at 1, 2 and 4 ranks on a 1M-triangle sphere: time and bytes.
mpi_out="$here/Testing/Benchmarks/SurfaceNormalsMPI.md"
if command -v mpiexec >/dev/null; then
  {
    echo "# Surface Normals under MPI: the seam exchange"
    echo
    echo "\`bash Scripts/benchmark.sh\` (\`mpiexec -np N pvbatch Testing/Benchmarks/BenchSurfaceNormalsMPI.py\`),"
    echo "$(date -u +%Y-%m-%d), $(nproc) cores. reader (one .vtp piece) -> RedistributeDataSet -> Extract Surface ->"
    echo "Surface Normals (Max, Splitting off), no Ghost Cells Generator. Times: median of 7 executions, up to"
    echo "the data information gathered from every rank; without exchange = SeamExchange off (wrong at the"
    echo "seams: the pieces' own cost). Bytes: sent + received, and as a fraction of the whole mesh (float"
    echo "points, 64-bit connectivity)."
    echo
    echo "| ranks | triangles | with exchange (ms) | without exchange (ms) | bytes, rank 0 | bytes, most by one rank | bytes, all ranks |"
    echo "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
  } >"$mpi_out"
  for ranks in 1 2 4; do
    LOCALILLUMINATION_PLUGIN=$(li_plugin "$build") \
      xvfb-run -a mpiexec --allow-run-as-root --oversubscribe -np "$ranks" pvbatch \
      "$here/Testing/Benchmarks/BenchSurfaceNormalsMPI.py" --out "$mpi_out"
  done
  echo "benchmark: $mpi_out"
fi
/usr/bin/python3 "$here/Testing/Benchmarks/Report.py" "$here/Testing/Benchmarks" "bash Scripts/benchmark.sh"
echo "benchmark: Testing/Benchmarks/REPORT.md (and {SurfaceNormals,SurfaceNormalsDefaults,ReflectionVectors,PhongMapper,PhongMapperJit}.md)"
