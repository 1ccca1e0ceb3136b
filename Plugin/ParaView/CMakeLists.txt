# The ParaView plugin: server-manager XML over the LocalIllumination modules.
# The modules are built once at the top level (Filters and Rendering for plain
# VTK users too, Representations with ParaView) and wrapped for ParaView's
# client-server layer here.
#
# With the Python wrapping (Wrapping/Python), the plugin imports the package
# localillumination when it loads in a process with Python, so that the
# proxies' client-side objects have their own classes in Python
# (LocalIlluminationPythonImport.h).
set(_li_plugin_python)
if(LOCALILLUMINATION_WRAP_PYTHON)
  set(_li_plugin_python
    SOURCES LocalIlluminationPythonImport.cxx LocalIlluminationPythonImport.h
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
paraview_add_plugin(LocalIllumination
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES LocalIllumination::Filters LocalIllumination::IO LocalIllumination::ParaViewIO LocalIllumination::Rendering
    LocalIllumination::Representations
  SERVER_MANAGER_XML
    LocalIlluminationFilters.xml
    LocalIlluminationIO.xml
    LocalIlluminationLights.xml
    LocalIlluminationRepresentations.xml
    ${_li_legacy_xml}
  PYTHON_MODULES localillumination.py
  # ParaView's help pages of every proxy and property, from the XML's
  # <Documentation> (needs Qt5 Help, from Scripts/setup.sh).
  XML_DOCUMENTATION ON
  ${_li_plugin_python})
if(LOCALILLUMINATION_WRAP_PYTHON)
  target_compile_definitions(LocalIllumination PRIVATE
    "LOCALILLUMINATION_PYTHON_RELATIVE_DIR=\"${LOCALILLUMINATION_PYTHON_FROM_PLUGIN}\"")
  target_link_libraries(LocalIllumination PRIVATE VTK::PythonInterpreter)
  set_source_files_properties(LocalIlluminationPythonImport.cxx PROPERTIES
    COMPILE_OPTIONS "${LOCALILLUMINATION_WARNING_FLAGS}")
endif()
