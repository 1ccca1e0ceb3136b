# The ParaView plugin: server-manager XML over the LocalIllumination modules.
# The modules are built once at the top level (Filters and Rendering for plain
# VTK users too, Representations with ParaView) and wrapped for ParaView's
# client-server layer here.
#
# With the Python wrapping (Wrapping/Python), the plugin imports the package
# localillumination when it loads in a process with Python, so that the
# proxies' client-side objects have their own classes in Python
# (LocalIlluminationPythonImport.h).
set(_li_plugin_sources)
set(_li_plugin_python)
if(LOCALILLUMINATION_WRAP_PYTHON)
  list(APPEND _li_plugin_sources LocalIlluminationPythonImport.cxx LocalIlluminationPythonImport.h)
  set(_li_plugin_python
    INITIALIZERS LocalIlluminationImportPython
    EXTRA_INCLUDES LocalIlluminationPythonImport.h)
endif()
# The plugin never replaces a proxy ParaView ships; the Surface Normals
# filter is WeightedSurfaceNormals, and its old name SurfaceNormals stays an
# alias only where ParaView has no filter of that name (5.11).
set(_li_legacy_xml)
if(ParaView_VERSION VERSION_LESS 5.12)
  set(_li_legacy_xml LocalIlluminationLegacy.xml)
endif()
set(_li_plugin_xmls
  LocalIlluminationFilters.xml
  LocalIlluminationIO.xml
  LocalIlluminationLights.xml
  LocalIlluminationRepresentations.xml
  ${_li_legacy_xml})
# The help pages of every proxy and property, from the XML's <Documentation>
# (*Help*, and each filter's `?`). ParaView makes them under Qt 5 (5.11:
# XML_DOCUMENTATION, with Qt 5's xmlpatterns and Help from Scripts/setup.sh);
# under Qt 6 (5.13) it cannot, and Help/HelpPages.cmake makes the same pages
# and registers them with the GUI's help engine. Either way the .qch is
# paraview_help/LocalIllumination.qch (Testing/ParaView checks it).
# (LOCALILLUMINATION_HELP_PAGES_FROM: CMakeLists.txt decides.)
set(_li_plugin_help XML_DOCUMENTATION ON)
if(LOCALILLUMINATION_HELP_PAGES_FROM STREQUAL "localillumination")
  include(Help/HelpPages.cmake)
  localillumination_help_pages(XMLS ${_li_plugin_xmls} INTERFACES _li_help_interfaces SOURCES _li_help_sources)
  set(_li_plugin_help XML_DOCUMENTATION OFF UI_INTERFACES ${_li_help_interfaces})
  list(APPEND _li_plugin_sources ${_li_help_sources})
endif()
paraview_add_plugin(LocalIllumination
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES LocalIllumination::Filters LocalIllumination::IO LocalIllumination::ParaViewIO LocalIllumination::Rendering
    LocalIllumination::Representations
  SERVER_MANAGER_XML ${_li_plugin_xmls}
  PYTHON_MODULES localillumination.py
  SOURCES ${_li_plugin_sources}
  ${_li_plugin_help}
  ${_li_plugin_python})
if(LOCALILLUMINATION_HELP_PAGES_FROM STREQUAL "localillumination")
  localillumination_help_pages_target()
else()
  # ParaView 5.11's rules make the pages depend on the list of XML files, not
  # on the files, and the .qch on the pages' target, not on the pages: after
  # an XML change an incremental build would keep the old pages. Add the
  # file-level dependencies.
  set(_li_help_dir "${CMAKE_CURRENT_BINARY_DIR}/paraview_help")
  add_custom_command(OUTPUT "${_li_help_dir}/LocalIllumination_doc.xslt" APPEND DEPENDS ${_li_plugin_xmls})
  add_custom_command(OUTPUT "${_li_help_dir}/LocalIllumination.qch" APPEND
    DEPENDS "${_li_help_dir}/LocalIllumination_doc.xslt")
endif()
# For Testing/ParaView's checks of the help pages.
set(_li_absolute_xmls)
foreach(_li_xml IN LISTS _li_plugin_xmls)
  list(APPEND _li_absolute_xmls "${CMAKE_CURRENT_SOURCE_DIR}/${_li_xml}")
endforeach()
set(LOCALILLUMINATION_PLUGIN_XMLS "${_li_absolute_xmls}" CACHE INTERNAL "The plugin's server-manager XML files")
set(LOCALILLUMINATION_HELP_QCH "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/LocalIllumination.qch" CACHE INTERNAL
  "The plugin's compressed help file")
if(LOCALILLUMINATION_WRAP_PYTHON)
  target_compile_definitions(LocalIllumination PRIVATE
    "LOCALILLUMINATION_PYTHON_RELATIVE_DIR=\"${LOCALILLUMINATION_PYTHON_FROM_PLUGIN}\"")
  target_link_libraries(LocalIllumination PRIVATE VTK::PythonInterpreter)
  set_source_files_properties(LocalIlluminationPythonImport.cxx PROPERTIES
    COMPILE_OPTIONS "${LOCALILLUMINATION_WARNING_FLAGS}")
endif()
