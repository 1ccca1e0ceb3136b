# LocalIllumination::Core: the local illumination model in plain C++17 + GLM.
# No VTK header may be included here (Testing/Core checks it).
add_library(LocalIlluminationCore
  li/Environment.cxx
  li/MeshTopology.cxx
  li/Orientation.cxx
  li/PhongShading.cxx
  li/PointNormals.cxx
  li/ReflectionVectors.cxx
  li/SeamExchange.cxx
  li/SharpEdges.cxx
  li/SurfaceNormals.cxx)
# The reflection pass's tile loops (sqrt, division, selects) vectorize only
# without errno for sqrt and without the assumption that FP exceptions are
# observed; neither flag changes a result (IEEE rounding is kept). No FMA
# contraction, so that its SIMD clones (SSE2, AVX2, AVX-512F) give identical bits.
# The face normals' block of square roots and divisions (li/PointNormals.cxx)
# vectorizes under the same flags.
set_source_files_properties(li/ReflectionVectors.cxx li/PointNormals.cxx PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-fno-math-errno;-fno-trapping-math;-ffp-contract=off>")
add_library(LocalIllumination::Core ALIAS LocalIlluminationCore)
set_target_properties(LocalIlluminationCore PROPERTIES EXPORT_NAME Core)
target_include_directories(LocalIlluminationCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/LocalIllumination>)
find_package(Threads REQUIRED)
target_link_libraries(LocalIlluminationCore PUBLIC glm::glm Threads::Threads)
target_compile_features(LocalIlluminationCore PUBLIC cxx_std_17)
localillumination_warnings(LocalIlluminationCore)

install(TARGETS LocalIlluminationCore EXPORT LocalIlluminationTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY li DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/LocalIllumination FILES_MATCHING PATTERN "*.h")
