# A VTK C++ project that uses an installed LocalIllumination (the README's
# ten-line example). Built and run by the Consumer.FindPackage test.
cmake_minimum_required(VERSION 3.16)
project(LocalIlluminationConsumer LANGUAGES C CXX)
find_package(LocalIllumination 0.1 REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingOpenGL2)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE LocalIllumination::Filters LocalIllumination::IO LocalIllumination::Rendering VTK::FiltersSources
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS consumer MODULES LocalIllumination::Filters LocalIllumination::IO LocalIllumination::Rendering
  VTK::FiltersSources VTK::RenderingOpenGL2)
