# LocalIllumination::IO: vtkOpenImageIOReader, a vtkImageReader2 over
# OpenImageIO. OIIO is a private dependency: no OIIO header in the module's
# public headers, and consumers of the installed module link it only through
# the shared library.
find_package(LocalIlluminationOpenImageIO REQUIRED)
vtk_module_add_module(LocalIllumination::IO
  CLASSES vtkOpenImageIOReader)
vtk_module_link(LocalIllumination::IO PRIVATE OpenImageIO::OpenImageIO)
vtk_module_compile_options(LocalIllumination::IO PRIVATE ${LOCALILLUMINATION_WARNING_FLAGS})
