# The plugin's help pages where ParaView cannot make them: under Qt 6.
#
# ParaView 5.11 (Qt 5) makes them itself from the plugin's XML
# (paraview_add_plugin's XML_DOCUMENTATION: paraview_client_documentation
# runs Qt 5's xmlpatterns, paraview_client_generate_help runs qhelpgenerator,
# the .qch is embedded in the plugin and vtkPVPlugin::GetBinaryResources hands
# it to the GUI's help engine). Under Qt 6 ParaView skips all of it: Qt 6 has
# no xmlpatterns (ParaView issue 19742). localillumination_help_pages() does
# the same steps with what Qt 6 has:
#
#   1. HelpPages.py makes the HTML pages from the XML, as ParaView's XSL
#      would (the only step that needed xmlpatterns);
#   2. ParaView's own paraview_client_generate_help writes the help project
#      (.qhp) and runs Qt 6's qhelpgenerator, into paraview_help/ as in Qt 5;
#   3. ParaView's ProcessXML embeds the .qch in the plugin (base64), as
#      paraview_add_plugin does;
#   4. an auto-start interface (pqLocalIlluminationHelpPages) registers it
#      with the GUI's help engine when the plugin loads in the GUI, the job
#      GetBinaryResources and pqPluginDocumentationBehavior do under Qt 5
#      (paraview_add_plugin offers no way to add a binary resource).
#
# localillumination_help_pages(XMLS <xml>... INTERFACES <var> SOURCES <var>)
# sets the UI_INTERFACES and SOURCES that the plugin LocalIllumination's
# paraview_add_plugin needs for step 4; the targets are LocalIllumination_doc
# and LocalIllumination_qch, the names ParaView gives its own, and the .qch is
# paraview_help/LocalIllumination.qch, as under Qt 5. Call
# localillumination_help_pages_target() after paraview_add_plugin.
set(_li_help_pages_dir "${CMAKE_CURRENT_LIST_DIR}")

function(localillumination_help_pages)
  cmake_parse_arguments(PARSE_ARGV 0 _li_help "" "INTERFACES;SOURCES" "XMLS")
  if(_li_help_UNPARSED_ARGUMENTS OR NOT _li_help_XMLS OR NOT _li_help_INTERFACES OR NOT _li_help_SOURCES)
    message(FATAL_ERROR "localillumination_help_pages(XMLS <xml>... INTERFACES <var> SOURCES <var>)")
  endif()
  # Qt 6's Help and qhelpgenerator, found with ParaView (CMakeLists.txt).
  if(NOT TARGET Qt6::Help OR NOT TARGET Qt6::qhelpgenerator)
    message(FATAL_ERROR "localillumination_help_pages: Qt 6's Help and qhelpgenerator are not found")
  endif()
  if(NOT TARGET Python3::Interpreter)
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
  endif()

  set(_xmls)
  foreach(_xml IN LISTS _li_help_XMLS)
    get_filename_component(_xml "${_xml}" ABSOLUTE)
    list(APPEND _xmls "${_xml}")
  endforeach()
  set(_plugin LocalIllumination) # the namespace LocalIllumination.org
  set(_dir "${CMAKE_CURRENT_BINARY_DIR}/paraview_help")
  set(_stamp "${_dir}/${_plugin}_pages.txt")

  # 1. The pages (the stamp lists them).
  add_custom_command(
    OUTPUT "${_stamp}"
    COMMAND Python3::Interpreter "${_li_help_pages_dir}/HelpPages.py" --output-dir "${_dir}" --stamp "${_stamp}"
      --name "${_plugin}" ${_xmls}
    DEPENDS ${_xmls} "${_li_help_pages_dir}/HelpPages.py"
    COMMENT "Generating the help pages of ${_plugin} (Qt ${PARAVIEW_QT_MAJOR_VERSION}: HelpPages.py)"
    VERBATIM)
  add_custom_target("${_plugin}_doc" DEPENDS "${_stamp}")

  # 2. The .qhp and the .qch, as ParaView makes them (namespace
  # <name>.org, virtual folder <name>: what pqHelpReaction looks up).
  paraview_client_generate_help(
    NAME "${_plugin}"
    TARGET "${_plugin}_qch"
    OUTPUT_DIR "${_dir}"
    OUTPUT_PATH _qch
    DEPENDS "${_plugin}_doc" "${_stamp}"
    PATTERNS "*.html")

  # 3. The .qch in a header, base64, as paraview_add_plugin embeds it.
  set(_header "${CMAKE_CURRENT_BINARY_DIR}/${_plugin}_qch.h")
  add_custom_command(
    OUTPUT "${_header}"
    COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} "$<TARGET_FILE:ParaView::ProcessXML>" -base64 "${_header}" \"\" _qch _qch "${_qch}"
    DEPENDS "${_qch}" "${_plugin}_qch" "$<TARGET_FILE:ParaView::ProcessXML>"
    COMMENT "Generating header for ${_plugin} documentation")
  set_source_files_properties("${_header}" PROPERTIES SKIP_AUTOMOC ON)

  # 4. The auto-start interface that registers it.
  paraview_plugin_add_auto_start(
    CLASS_NAME pqLocalIlluminationHelpPages
    INTERFACES _interfaces
    SOURCES _sources)
  set(_own_source "${_li_help_pages_dir}/pqLocalIlluminationHelpPages.cxx")
  set_source_files_properties("${_own_source}" PROPERTIES COMPILE_OPTIONS "${LOCALILLUMINATION_WARNING_FLAGS}")
  set("${_li_help_INTERFACES}" ${_interfaces} PARENT_SCOPE)
  set("${_li_help_SOURCES}" ${_sources} "${_own_source}" "${_li_help_pages_dir}/pqLocalIlluminationHelpPages.h"
    "${_header}" PARENT_SCOPE)
endfunction()

# localillumination_help_pages_target(): what the plugin's target needs once
# paraview_add_plugin made it: the auto-start's header and the generated
# header on its include path, Qt 6 Help and ParaView's pqCore.
function(localillumination_help_pages_target)
  target_include_directories(LocalIllumination PRIVATE "${_li_help_pages_dir}" "${CMAKE_CURRENT_BINARY_DIR}")
  target_link_libraries(LocalIllumination PRIVATE ParaView::pqCore Qt6::Help)
endfunction()
