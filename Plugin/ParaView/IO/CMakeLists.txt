# LocalIllumination::ParaViewIO: vtkOpenImageIONetworkSource, the image of the
# plugin's OpenImageIOTexture (ParaView's vtkNetworkImageSource with the
# OpenImageIO reader instead of its fixed reader list).
vtk_module_add_module(LocalIllumination::ParaViewIO
  CLASSES vtkOpenImageIONetworkSource)
vtk_module_compile_options(LocalIllumination::ParaViewIO PRIVATE ${LOCALILLUMINATION_WARNING_FLAGS})
