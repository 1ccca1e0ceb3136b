# LocalIllumination::Rendering: the lecture's Phong model in the shader.
#   vtkPhongSettings          the settings, shared by mappers (public)
#   vtkPhongMapper            polydata (public)
#   vtkCompositePhongMapper   composite data, as ParaView needs (public)
#   PhongShaderSource         GLSL assembly: the signature and its code
#   PhongScene                scene conversion: VTK lights and material in view coordinates
#   PhongUniforms             the scene's values on a program
#   PhongMapperCore           per-primitive cache, rebuild decision, input checks
#   PhongOverrides            the vtkOpenGLPolyDataMapper overrides, written once
#   PhongEnvironment          the mirror term's texture
# The GLSL lives in glsl/*.glsl and is embedded at build time with
# vtk_encode_string (as VTK's Rendering/OpenGL2).
set(classes
  vtkCompositePhongMapper
  vtkPhongMapper
  vtkPhongSettings)

set(shader_files
  glsl/PhongTerms.glsl
  glsl/PhongLights.glsl
  glsl/Environment.glsl)

set(sources
  PhongEnvironment.cxx
  PhongMapperCore.cxx
  PhongScene.cxx
  PhongShaderSource.cxx
  PhongUniforms.cxx)
set(private_headers
  PhongEnvironment.h
  PhongMapperCore.h
  PhongOverrides.h
  PhongScene.h
  PhongShaderSource.h
  PhongUniforms.h)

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

# The composite mapper's superclass: LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS.
configure_file(LocalIlluminationRenderingConfigure.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/LocalIlluminationRenderingConfigure.h" @ONLY)

vtk_module_add_module(LocalIllumination::Rendering
  CLASSES ${classes}
  HEADERS "${CMAKE_CURRENT_BINARY_DIR}/LocalIlluminationRenderingConfigure.h"
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(LocalIllumination::Rendering PRIVATE LocalIllumination::Core)
vtk_module_compile_options(LocalIllumination::Rendering PRIVATE ${LOCALILLUMINATION_WARNING_FLAGS})
