# LocalIllumination::Rendering: vtkPhongMapper and vtkCompositePhongMapper, the
# lecture's Phong model in the shader. The GLSL lives in glsl/*.glsl and is
# embedded at build time with vtk_encode_string (as VTK's Rendering/OpenGL2).
set(classes
  vtkCompositePhongMapper
  vtkPhongMapper)

set(shader_files
  glsl/PhongTerms.glsl
  glsl/PhongLights.glsl
  glsl/Environment.glsl)

set(sources
  PhongEnvironment.cxx
  PhongShaderGenerator.cxx)
set(private_headers
  PhongEnvironment.h
  PhongMapperSettings.h
  PhongShaderGenerator.h)

foreach(shader_file IN LISTS shader_files)
  get_filename_component(shader_name "${shader_file}" NAME_WE)
  vtk_encode_string(
    INPUT "${shader_file}"
    NAME "${shader_name}GLSL"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND sources "${source}")
  list(APPEND private_headers "${header}")
endforeach()

vtk_module_add_module(LocalIllumination::Rendering
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(LocalIllumination::Rendering PRIVATE LocalIllumination::Core)
vtk_module_compile_options(LocalIllumination::Rendering PRIVATE ${LOCALILLUMINATION_WARNING_FLAGS})
