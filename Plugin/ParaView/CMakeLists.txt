# The ParaView plugin: server-manager XML over the LocalIllumination modules.
# The modules are built once at the top level (for plain VTK users too) and
# wrapped for ParaView's client-server layer here.
set(_li_plugin_modules LocalIllumination::Filters)
set(_li_plugin_xml LocalIlluminationFilters.xml LocalIlluminationLights.xml)

paraview_add_plugin(LocalIllumination
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES ${_li_plugin_modules}
  SERVER_MANAGER_XML ${_li_plugin_xml}
  # The generated help needs Qt5 development files and qhelpgenerator; the
  # <Documentation> of every property still shows as its tooltip.
  XML_DOCUMENTATION OFF)
