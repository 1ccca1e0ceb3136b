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
li_add_gtest(TestPhongShading
  SOURCES TestPhongShading.cxx
  LIBRARIES LocalIllumination::Filters LocalIlluminationTestHeaders VTK::RenderingCore VTK::FiltersSources VTK::CommonDataModel
  LABELS filters)
# vtkGhostCellsGenerator (VTK::FiltersParallelDIY2) is optional for the ghost-cell test.
set(_li_surface_normals_ghosts)
if(TARGET VTK::FiltersParallelDIY2)
  set(_li_surface_normals_ghosts VTK::FiltersParallelDIY2)
else()
  li_tests_left_out("VTK::FiltersParallelDIY2 not found: the ghost-cell tests of TestSurfaceNormals skipped")
endif()
li_add_gtest(TestSurfaceNormals
  SOURCES TestSurfaceNormals.cxx
  LIBRARIES LocalIllumination::Filters LocalIllumination::Core LocalIlluminationTestHeaders VTK::FiltersCore VTK::FiltersSources
    VTK::CommonDataModel VTK::CommonExecutionModel ${_li_surface_normals_ghosts}
  LABELS filters)
if(TARGET VTK::FiltersParallelDIY2)
  target_compile_definitions(TestSurfaceNormals PRIVATE LI_HAVE_GHOST_CELLS_GENERATOR)
endif()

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
