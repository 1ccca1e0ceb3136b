# The ParaView plugin: server-manager XML over the LocalIllumination modules.
# The modules are built once at the top level (Filters and Rendering for plain
# VTK users too, Representations with ParaView) and wrapped for ParaView's
# client-server layer here.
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
  PYTHON_MODULES localillumination.py
  # ParaView's help pages of every proxy and property, from the XML's
  # <Documentation> (needs Qt5 Help, from Scripts/setup.sh).
  XML_DOCUMENTATION ON)
