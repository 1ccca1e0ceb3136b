# A C++ demo without ParaView: a scene rendered by the CPU Phong core
# (ray-cast) beside VTK's stock rendering of the same scene. (The README's
# main job is the ParaView demo, Scripts/demo.sh.)
add_executable(LocalIlluminationDemo LocalIlluminationDemo.cxx)
target_link_libraries(LocalIlluminationDemo PRIVATE LocalIllumination::Core LocalIlluminationTesting
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources)
vtk_module_autoinit(TARGETS LocalIlluminationDemo MODULES VTK::RenderingOpenGL2)
localillumination_warnings(LocalIlluminationDemo)
