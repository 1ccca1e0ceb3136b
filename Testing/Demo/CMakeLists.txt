# The README's main job until the ParaView demo lands: a scene rendered by the
# CPU Phong core (ray-cast) beside VTK's stock rendering of the same scene.
add_executable(LocalIlluminationDemo LocalIlluminationDemo.cxx)
target_link_libraries(LocalIlluminationDemo PRIVATE LocalIllumination::Core LocalIlluminationTesting
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources)
vtk_module_autoinit(TARGETS LocalIlluminationDemo MODULES VTK::RenderingOpenGL2)
localillumination_warnings(LocalIlluminationDemo)
