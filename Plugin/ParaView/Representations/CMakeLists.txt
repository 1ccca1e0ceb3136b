# LocalIllumination::Representations: ParaView-only classes (RemotingViews):
# the Phong Surface representation and the Light proxy's Specular Color.
vtk_module_add_module(LocalIllumination::Representations
  CLASSES
    vtkPhongSurfaceRepresentation
    vtkSILightSeparateSpecularColorProperty
    vtkSILightSpecularColorProperty
    vtkSMLightSpecularColorProperty)
vtk_module_compile_options(LocalIllumination::Representations PRIVATE ${LOCALILLUMINATION_WARNING_FLAGS})
