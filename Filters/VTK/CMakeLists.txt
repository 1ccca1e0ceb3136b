# LocalIllumination::Filters: VTK adapters over LocalIllumination::Core.
# Each filter validates its input, fetches arrays, calls the core and wraps
# the result; the math lives in Filters/Core.
set(classes
  vtkImplicitNormals
  vtkLightingAlgorithm
  vtkPhongLobeSource
  vtkPhongShading
  vtkReflectionVectors
  vtkSurfaceNormals)

vtk_module_add_module(LocalIllumination::Filters
  CLASSES ${classes}
  HEADERS EnvironmentInput.h PhongMapping.h
  SOURCES EnvironmentInput.cxx PhongMapping.cxx LightingInputs.cxx ArrayRecycler.cxx ControllerCommunicator.cxx PolyDataArrays.cxx
  PRIVATE_HEADERS ArrayRecycler.h CompositeLeaves.h LightingInputs.h NormalsOutput.h ControllerCommunicator.h PolyDataArrays.h
    VtkCompatibility.h)
vtk_module_link(LocalIllumination::Filters PUBLIC LocalIllumination::Core)
vtk_module_compile_options(LocalIllumination::Filters PRIVATE ${LOCALILLUMINATION_WARNING_FLAGS})
vtk_module_definitions(LocalIllumination::Filters PRIVATE
  LOCALILLUMINATION_VTK_HAS_CHECK_ABORT=$<BOOL:${LOCALILLUMINATION_VTK_HAS_CHECK_ABORT}>
  LOCALILLUMINATION_VTK_STATIC_CELL_LINKS=$<BOOL:${LOCALILLUMINATION_VTK_STATIC_CELL_LINKS}>)
