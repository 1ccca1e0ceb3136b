# Python wrapping of the LocalIllumination VTK modules (VTK's
# vtk_module_wrap_python, the vtkWrapPython of the VTK we build against).
#
# Every VTK module of the top level's scan (_li_modules: Filters, Rendering
# and, with ParaView, Representations) is wrapped; a module added to that scan
# later (LocalIllumination::IO) is wrapped with no change here. A module that
# must not be wrapped says so in its vtk.module (EXCLUDE_WRAP).
#
# Layout, the same in the build tree and under an install prefix:
#   <libdir>/pythonX.Y/site-packages/localillumination/
#     __init__.py            imports every wrapped module, re-exports its vtk* classes
#     _plugin.py             the plugin's helpers (Plugin/ParaView/localillumination.py)
#     modules/__init__.py    the list of wrapped modules
#     modules/LocalIlluminationFilters.so, modules/LocalIlluminationRendering.so, ...
# The package name follows ParaView's: `paraview` (helpers) with its wrapped
# modules in `paraview.modules`; VTK's are `vtkmodules.vtk<Module>`, each named
# by its module's library name, as ours (LocalIlluminationFilters).
vtk_module_python_default_destination(LOCALILLUMINATION_PYTHON_DESTINATION)
set(LOCALILLUMINATION_PYTHON_DESTINATION "${LOCALILLUMINATION_PYTHON_DESTINATION}" PARENT_SCOPE)
set(_li_python_package_dir "${PROJECT_BINARY_DIR}/${LOCALILLUMINATION_PYTHON_DESTINATION}/localillumination")

# The Python modules (<site-packages>/localillumination/modules) find the
# libraries in <libdir> relative to themselves.
file(RELATIVE_PATH _li_python_to_lib "/${LOCALILLUMINATION_PYTHON_DESTINATION}/localillumination/modules"
  "/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/${_li_python_to_lib}")

vtk_module_wrap_python(
  MODULES             ${_li_modules}
  TARGET              LocalIllumination::pythonmodules
  WRAPPED_MODULES     _li_python_wrapped
  PYTHON_PACKAGE      "localillumination.modules"
  MODULE_DESTINATION  "${LOCALILLUMINATION_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/LocalIllumination"
  ${LOCALILLUMINATION_WRAP_PYTHON_HEADERS_ARGS}
  INSTALL_EXPORT      LocalIlluminationPython
  BUILD_STATIC        OFF)
if(NOT _li_python_wrapped)
  message(FATAL_ERROR "LocalIllumination: no module could be wrapped for Python")
endif()

# modules/__init__.py names the wrapped modules by their Python names (the
# modules' library names), and those that need ParaView.
set(LOCALILLUMINATION_PYTHON_MODULES "")
set(LOCALILLUMINATION_PYTHON_PARAVIEW_MODULES "")
foreach(_li_module IN LISTS _li_python_wrapped)
  get_target_property(_li_library "${_li_module}" INTERFACE_vtk_module_library_name)
  string(APPEND LOCALILLUMINATION_PYTHON_MODULES "    \"${_li_library}\",\n")
  get_target_property(_li_depends "${_li_module}" INTERFACE_vtk_module_depends)
  if(_li_depends MATCHES "(^|;)ParaView::")
    string(APPEND LOCALILLUMINATION_PYTHON_PARAVIEW_MODULES "    \"${_li_library}\",\n")
  endif()
endforeach()
configure_file(localillumination/modules/__init__.py.in "${_li_python_package_dir}/modules/__init__.py" @ONLY)
configure_file(localillumination/__init__.py "${_li_python_package_dir}/__init__.py" COPYONLY)
configure_file("${PROJECT_SOURCE_DIR}/Plugin/ParaView/localillumination.py" "${_li_python_package_dir}/_plugin.py"
  COPYONLY)
install(FILES "${_li_python_package_dir}/__init__.py" "${_li_python_package_dir}/_plugin.py"
  DESTINATION "${LOCALILLUMINATION_PYTHON_DESTINATION}/localillumination" COMPONENT python)
install(FILES "${_li_python_package_dir}/modules/__init__.py"
  DESTINATION "${LOCALILLUMINATION_PYTHON_DESTINATION}/localillumination/modules" COMPONENT python)
