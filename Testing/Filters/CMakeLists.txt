# Tests of the VTK filters in LocalIllumination::Filters.
li_add_gtest(TestImplicitNormals
  SOURCES TestImplicitNormals.cxx
  LIBRARIES LocalIllumination::Filters LocalIlluminationTestHeaders VTK::FiltersSources VTK::CommonDataModel
  LABELS filters)
li_add_gtest(TestPhongMapping
  SOURCES TestPhongMapping.cxx
  LIBRARIES LocalIllumination::Filters VTK::RenderingCore VTK::CommonCore
  LABELS filters)
li_add_gtest(TestReflectionVectors
  SOURCES TestReflectionVectors.cxx
  LIBRARIES LocalIllumination::Filters LocalIlluminationTestHeaders VTK::RenderingCore VTK::FiltersSources VTK::CommonDataModel
  LABELS filters)
li_add_gtest(TestEnvironmentInput
  SOURCES TestEnvironmentInput.cxx
  LIBRARIES LocalIllumination::Filters LocalIlluminationTestHeaders VTK::RenderingCore VTK::CommonDataModel VTK::CommonExecutionModel
  LABELS filters)
li_add_gtest(TestPhongShading
  SOURCES TestPhongShading.cxx
  LIBRARIES LocalIllumination::Filters LocalIlluminationTestHeaders VTK::RenderingCore VTK::FiltersSources VTK::CommonDataModel
  LABELS filters)
# vtkGhostCellsGenerator (VTK::FiltersParallelDIY2) for the ghost-cell tests:
# ParaView's VTKs have it; Debian's VTK 9.1 is built without that module, so
# there (a property of that VTK, nothing a set-up could install) the tests
# are not built, with a STATUS line, even in CI.
set(_li_surface_normals_ghosts)
if(TARGET VTK::FiltersParallelDIY2)
  set(_li_surface_normals_ghosts VTK::FiltersParallelDIY2)
else()
  message(STATUS "VTK ${VTK_VERSION} has no VTK::FiltersParallelDIY2 (vtkGhostCellsGenerator): "
    "the ghost-cell tests of TestSurfaceNormals are not built")
endif()
li_add_gtest(TestSurfaceNormals
  SOURCES TestSurfaceNormals.cxx ${PROJECT_SOURCE_DIR}/Testing/Core/Reference/ReferenceTopology.cxx
  LIBRARIES LocalIllumination::Filters LocalIllumination::Core LocalIlluminationTestHeaders VTK::FiltersCore VTK::FiltersSources
    VTK::CommonDataModel VTK::CommonExecutionModel ${_li_surface_normals_ghosts}
  LABELS filters)
if(TARGET VTK::FiltersParallelDIY2)
  target_compile_definitions(TestSurfaceNormals PRIVATE LI_HAVE_GHOST_CELLS_GENERATOR)
endif()
# The reference topology (Testing/Core/Reference), the benchmark's mesh
# readers and CGAL's real meshes (unpacked by Scripts/setup.sh).
target_include_directories(TestSurfaceNormals PRIVATE
  ${PROJECT_SOURCE_DIR}/Testing/Core ${PROJECT_SOURCE_DIR}/Testing/Benchmarks)
set(LOCALILLUMINATION_REAL_MESHES "${CMAKE_BINARY_DIR}/_deps/cgal-meshes" CACHE PATH
  "CGAL's data/meshes (Debian's libcgal-demo, unpacked by Scripts/setup.sh) for the real-mesh tests")
if(NOT EXISTS "${LOCALILLUMINATION_REAL_MESHES}/refined_elephant.off")
  li_tests_left_out("no CGAL meshes in ${LOCALILLUMINATION_REAL_MESHES}: SurfaceNormals.RealMeshes* will fail (run Scripts/setup.sh)")
endif()
target_compile_definitions(TestSurfaceNormals PRIVATE LI_REAL_MESHES="${LOCALILLUMINATION_REAL_MESHES}")

li_add_gtest(TestPhongLobeSource
  SOURCES TestPhongLobeSource.cxx
  LIBRARIES LocalIllumination::Filters
  LABELS filters)

li_add_gtest(TestBadInput
  SOURCES TestBadInput.cxx
  LIBRARIES LocalIllumination::Filters LocalIlluminationTestHeaders VTK::RenderingCore
    VTK::CommonDataModel
  LABELS filters)

li_add_gtest(TestDeterminism
  SOURCES TestDeterminism.cxx
  LIBRARIES LocalIllumination::Filters LocalIlluminationTestHeaders VTK::RenderingCore VTK::FiltersSources VTK::CommonDataModel
  LABELS filters)

li_add_gtest(TestArrayRecycler
  SOURCES TestArrayRecycler.cxx
  LIBRARIES LocalIllumination::Filters VTK::RenderingCore VTK::FiltersSources VTK::CommonDataModel
  LABELS filters)
