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

li_add_gtest(TestPhongMapper
  SOURCES TestPhongMapper.cxx
  LIBRARIES LocalIlluminationTesting LocalIllumination::Rendering VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources VTK::FiltersCore VTK::FiltersGeneral VTK::CommonTransforms
  VTK_MODULES VTK::RenderingOpenGL2
  DISPLAY
  LABELS render)

# Support for the accuracy test and the Phong mapper benchmark.
add_library(LocalIlluminationPhongAccuracy STATIC PhongAccuracy.cxx)
target_include_directories(LocalIlluminationPhongAccuracy PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(LocalIlluminationPhongAccuracy
  PUBLIC LocalIlluminationTesting VTK::RenderingCore
  PRIVATE LocalIllumination::Rendering LocalIllumination::Filters LocalIllumination::Core
    VTK::RenderingOpenGL2 VTK::FiltersSources VTK::CommonDataModel VTK::CommonMath)
localillumination_warnings(LocalIlluminationPhongAccuracy)

li_add_gtest(TestPhongMapperAccuracy
  SOURCES TestPhongMapperAccuracy.cxx
  LIBRARIES LocalIlluminationPhongAccuracy
  VTK_MODULES VTK::RenderingOpenGL2
  DISPLAY
  LABELS render)

li_add_gtest(TestPhongEnvironment
  SOURCES TestPhongEnvironment.cxx
  LIBRARIES LocalIlluminationPhongAccuracy LocalIllumination::Rendering LocalIllumination::Filters LocalIllumination::Core VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources VTK::CommonDataModel
  VTK_MODULES VTK::RenderingOpenGL2
  DISPLAY
  LABELS render)
target_compile_definitions(TestPhongEnvironment PRIVATE
  LI_ENVIRONMENT_DIR="${PROJECT_SOURCE_DIR}/Data/Environments")
