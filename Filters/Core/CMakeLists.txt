# LocalIllumination::Core: the local illumination model in plain C++17 + GLM.
# No VTK header may be included here (Testing/Core checks it).
add_library(LocalIlluminationCore
  li/MeshTopology.cxx
  li/PhongShading.cxx
  li/SurfaceNormals.cxx)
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
