# Unit tests of LocalIllumination::Core: analytic answers, no VTK.
li_add_gtest(TestCore
  SOURCES
    TestPlaneNormal.cxx
    TestImplicitNormal.cxx
    TestReflect.cxx
    TestReflectionVectors.cxx
    TestPhongTerms.cxx
    TestPhongShading.cxx
    TestEnvironment.cxx
    TestSurfaceNormals.cxx
    TestMeshTopology.cxx
    TestSeamExchange.cxx
    Reference/ReferenceTopology.cxx
  LIBRARIES LocalIllumination::Core
  LABELS core)

# The core must not include a VTK header. The second test feeds the check a
# file that does, and must see it rejected with the check's own message
# naming the file and its include line (any other failure, a broken script
# included, does not match and fails the test).
add_test(NAME Core.IsVtkFree
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/Filters/Core -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckVtkFree.cmake)
add_test(NAME Core.IsVtkFree.DetectsVtkInclude
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/VtkIncludeSample -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckVtkFree.cmake)
set_tests_properties(Core.IsVtkFree.DetectsVtkInclude PROPERTIES PASS_REGULAR_EXPRESSION
  "CMake Error at [^\n]*CheckVtkFree.cmake:[0-9]+ \\(message\\):\n  The core must stay VTK-free, but includes VTK headers:\n\n?    [^\n]*/VtkIncludeSample/UsesVtk.h: #include \"vtkObject.h\"")
set_tests_properties(Core.IsVtkFree Core.IsVtkFree.DetectsVtkInclude PROPERTIES LABELS core)
