# Tests of LocalIllumination::IO: images written with OpenImageIO in the test
# and read back through vtkOpenImageIOReader, and the committed environments.
find_package(LocalIlluminationOpenImageIO REQUIRED)
li_add_gtest(TestOpenImageIOReader
  SOURCES TestOpenImageIOReader.cxx
  LIBRARIES LocalIllumination::IO LocalIlluminationTestHeaders OpenImageIO::OpenImageIO VTK::CommonDataModel
    VTK::CommonExecutionModel
  LABELS io)
target_compile_definitions(TestOpenImageIOReader PRIVATE
  LI_ENVIRONMENTS_DIR="${PROJECT_SOURCE_DIR}/Data/Environments"
  LI_IO_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/images"
  LI_PLUGIN_IO_XML="${PROJECT_SOURCE_DIR}/Plugin/ParaView/LocalIlluminationIO.xml")
