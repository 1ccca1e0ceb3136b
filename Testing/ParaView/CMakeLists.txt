# ParaView tests: pvbatch scripts that load the plugin (under the Xvfb fixture).
find_program(LOCALILLUMINATION_PVBATCH NAMES pvbatch REQUIRED)
set(_li_plugin "${LOCALILLUMINATION_PLUGIN_DIR}/LocalIllumination/LocalIllumination.so")

# li_add_pvbatch_test(<name> <script>): pvbatch <script> with the plugin.
function(li_add_pvbatch_test name script)
  add_test(NAME ParaView.${name}
    COMMAND ${LI_WITH_DISPLAY} ${LOCALILLUMINATION_PVBATCH} "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  set_tests_properties(ParaView.${name} PROPERTIES
    ENVIRONMENT "LOCALILLUMINATION_PLUGIN=${_li_plugin};LOCALILLUMINATION_SOURCE_DIR=${PROJECT_SOURCE_DIR};LOCALILLUMINATION_OUTPUT_DIR=${PROJECT_BINARY_DIR}/Testing/Images"
    FIXTURES_REQUIRED Xvfb
    LABELS paraview
    TIMEOUT 300)
endfunction()

li_add_pvbatch_test(ImplicitNormals TestImplicitNormals.py)
li_add_pvbatch_test(PhongLobe TestPhongLobe.py)
li_add_pvbatch_test(PluginFilters TestPluginFilters.py)
li_add_pvbatch_test(PhongSurface TestPhongSurface.py)
