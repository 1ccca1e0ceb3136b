# Tests of the VTK filters in LocalIllumination::Filters.
li_add_gtest(TestImplicitNormals
  SOURCES TestImplicitNormals.cxx
  LIBRARIES LocalIllumination::Filters VTK::FiltersSources VTK::CommonDataModel
  LABELS filters)

li_add_gtest(TestPhongLobeSource
  SOURCES TestPhongLobeSource.cxx
  LIBRARIES LocalIllumination::Filters
  LABELS filters)
