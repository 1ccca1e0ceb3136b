# Render tests: offscreen, under the Xvfb fixture, against Data/Baselines.
li_add_gtest(TestImageCompare
  SOURCES TestImageCompare.cxx
  LIBRARIES LocalIlluminationTesting LocalIllumination::Core
  LABELS render)

li_add_gtest(TestStockRendering
  SOURCES TestStockRendering.cxx
  LIBRARIES LocalIlluminationTesting VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources VTK::FiltersCore
  VTK_MODULES VTK::RenderingOpenGL2
  DISPLAY
  LABELS render)
