#!/usr/bin/env bash
# Scripts/sanitize.sh [BUILD_DIR]: build the core, the filters, the mappers
# and their unit, stress and render tests with AddressSanitizer +
# UndefinedBehaviorSanitizer (no recovery; VTK, ParaView and Mesa stay
# uninstrumented) and run them, the render tests under their own Xvfb. Part
# of .ci/run. BUILD_DIR defaults to ./build-sanitize; the machine set-up is
# Scripts/setup.sh's.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
. "$here/Scripts/paths.sh"
build=${1:-"$here/build-sanitize"}
"$here/Scripts/cgal-meshes.sh" "$build/_deps/cgal-meshes"
# -O1 -g1: the optimization the sanitizers' documentation suggests, and line
# tables only, enough for symbolized reports. The longest unit to compile,
# li/PointNormals.cxx, takes 88 s instead of 183 s at RelWithDebInfo's
# -O2 -g (on a 2-core machine).
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCALILLUMINATION_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DLOCALILLUMINATION_BUILD_PLUGIN=OFF -DLOCALILLUMINATION_BUILD_BENCHMARKS=OFF \
  -DVTK_DIR="$(li_paraview_vtk_dir)" >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
tests=(Core/TestCore Filters/TestImplicitNormals Filters/TestPhongLobeSource Filters/TestPhongMapping
  Filters/TestPhongShading Filters/TestReflectionVectors Filters/TestSurfaceNormals
  Filters/TestBadInput Filters/TestDeterminism Filters/TestArrayRecycler Filters/TestEnvironmentInput
  IO/TestOpenImageIOReader)
# Render tests: leak checks off (Mesa's llvmpipe keeps its JIT and screen
# caches until exit, uninstrumented, so their leaks cannot be attributed).
render=(Rendering/TestImageCompare Rendering/TestStockRendering Rendering/TestPhongMapper
  Rendering/TestPhongMapperAccuracy Rendering/TestPhongEnvironment)
all=("${tests[@]}" "${render[@]}")
cmake --build "$build" -j"$(nproc)" --target "${all[@]##*/}"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$here/Testing/Support/lsan.supp"
export OMPI_MCA_mca_base_component_disable_dlclose=1
passed=0
failed=0
for t in "${tests[@]}"; do
  leaks=1
  # TestSurfaceNormals runs vtkGhostCellsGenerator, which starts OpenMPI; its
  # dlopen'ed components leak a few bytes that cannot be attributed.
  [ "${t##*/}" = TestSurfaceNormals ] && leaks=0
  if ASAN_OPTIONS="detect_leaks=$leaks:abort_on_error=0" "$build/Testing/$t" --gtest_brief=1; then
    passed=$((passed + 1))
  else
    echo "sanitize: ${t##*/} FAILED"
    failed=$((failed + 1))
  fi
done
# TestPhongEnvironment: the tests that drive the mapper's C++ side (texture
# conversion, upload, halving, bad images, the composite mapper's helpers,
# uniform-only changes); its image comparisons against the CPU twin, which
# spend their time in llvmpipe (uninstrumented), run in the test suite.
declare -A filter=([TestPhongEnvironment]="PhongEnvironmentBadInput.*:PhongEnvironment.CompositeMapperAndTheMappersOwnTexture:PhongEnvironmentSpecialization.ValueChangesRebuildNothing")
for t in "${render[@]}"; do
  if ASAN_OPTIONS="detect_leaks=0:abort_on_error=0" xvfb-run -a -s "-screen 0 1280x1024x24" \
    "$build/Testing/$t" --gtest_brief=1 --gtest_filter="${filter[${t##*/}]:-*}"; then
    passed=$((passed + 1))
  else
    echo "sanitize: ${t##*/} FAILED"
    failed=$((failed + 1))
  fi
done
echo "sanitize: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
