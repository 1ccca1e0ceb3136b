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
# The plugin replaces no proxy ParaView ships; ParaView's own normals filter
# works with it loaded.
li_add_pvbatch_test(StockProxiesUntouched TestStockProxiesUntouched.py)

# The same scripts run in pvpython (the client-side Python shell).
find_program(LOCALILLUMINATION_PVPYTHON NAMES pvpython REQUIRED)
add_test(NAME ParaView.PluginFilters.pvpython
  COMMAND ${LI_WITH_DISPLAY} ${LOCALILLUMINATION_PVPYTHON} --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginFilters.py")
set_tests_properties(ParaView.PluginFilters.pvpython PROPERTIES
  ENVIRONMENT "LOCALILLUMINATION_PLUGIN=${_li_plugin};LOCALILLUMINATION_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  FIXTURES_REQUIRED Xvfb LABELS paraview TIMEOUT 300)
li_add_pvbatch_test(PhongLobe TestPhongLobe.py)
li_add_pvbatch_test(PluginFilters TestPluginFilters.py)
li_add_pvbatch_test(PhongSurface TestPhongSurface.py)
li_add_pvbatch_test(LightSpecularColor TestLightSpecularColor.py)
# OpenDataFile on an EXR, and an EXR as the view's environment (the plugin's OpenImageIOTexture).
li_add_pvbatch_test(EnvironmentTexture TestEnvironmentTexture.py)
li_add_pvbatch_test(PhongSurfaceEnvironment TestPhongSurfaceEnvironment.py)
# Issue #22: the Phong Surface under the view's and the representation's
# features, against ParaView's Surface on VTK-exact scenes or the model.
li_add_pvbatch_test(PhongSurfaceBlocks TestPhongSurfaceBlocks.py)
li_add_pvbatch_test(PhongSurfaceBackfaces TestPhongSurfaceBackfaces.py)
li_add_pvbatch_test(PhongSurfaceMirrorNoLight TestPhongSurfaceMirrorNoLight.py)
li_add_pvbatch_test(PhongSurfaceHDRPasses TestPhongSurfaceHDRPasses.py)
li_add_pvbatch_test(PhongSurfaceViewFeatures TestPhongSurfaceViewFeatures.py)

# li_add_mpi_pvbatch_test(<name> <script> <ranks>...): mpiexec -np N pvbatch
# <script> for each N, as ParaView.<name>.npN (label mpi). Skipped without mpiexec.
find_program(LOCALILLUMINATION_MPIEXEC NAMES mpiexec)
function(li_add_mpi_pvbatch_test name script)
  if(NOT LOCALILLUMINATION_MPIEXEC)
    li_tests_left_out("mpiexec not found: ParaView.${name} MPI tests skipped")
    return()
  endif()
  foreach(ranks IN LISTS ARGN)
    add_test(NAME ParaView.${name}.np${ranks}
      COMMAND ${LI_WITH_DISPLAY} ${LOCALILLUMINATION_MPIEXEC} --allow-run-as-root --oversubscribe
        -np ${ranks} ${LOCALILLUMINATION_PVBATCH} "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
    set_tests_properties(ParaView.${name}.np${ranks} PROPERTIES
      ENVIRONMENT "LOCALILLUMINATION_PLUGIN=${_li_plugin};LOCALILLUMINATION_SOURCE_DIR=${PROJECT_SOURCE_DIR};LOCALILLUMINATION_OUTPUT_DIR=${PROJECT_BINARY_DIR}/Testing/Images;LOCALILLUMINATION_REAL_MESHES=${LOCALILLUMINATION_REAL_MESHES}"
      FIXTURES_REQUIRED Xvfb
      LABELS "paraview;mpi"
      PROCESSORS ${ranks}
      TIMEOUT 300)
  endforeach()
endfunction()

li_add_mpi_pvbatch_test(MPISurfaceNormals TestMPISurfaceNormals.py 1 2 4)
li_add_mpi_pvbatch_test(MPIPhongSurface TestMPIPhongSurface.py 1 2 4)
# Without a Ghost Cells Generator: the filter's own seam exchange (CGAL's
# fandisk from LOCALILLUMINATION_REAL_MESHES, see Testing/Filters).
li_add_mpi_pvbatch_test(MPISurfaceNormalsSeams TestMPISurfaceNormalsSeams.py 2 3 4)

# The plugin's help pages: the .qch that ParaView (Qt 5: 5.11) or the
# plugin's Help/HelpPages.py (Qt 6: 5.13) made, against the plugin's XML; where
# ParaView made it, HelpPages.py's pages against ParaView's too.
add_test(NAME ParaView.HelpPages
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/TestHelpPages.py" --qch "${LOCALILLUMINATION_HELP_QCH}"
    --pages-from ${LOCALILLUMINATION_HELP_PAGES_FROM} ${LOCALILLUMINATION_PLUGIN_XMLS})
set_tests_properties(ParaView.HelpPages PROPERTIES LABELS paraview TIMEOUT 60)
if(LOCALILLUMINATION_HELP_PAGES_FROM STREQUAL "paraview")
  add_test(NAME ParaView.HelpPages.SameAsQt5
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/TestHelpPages.py" --qch "${LOCALILLUMINATION_HELP_QCH}"
      --same-as-qt5 "${PROJECT_SOURCE_DIR}/Plugin/ParaView/Help/HelpPages.py" ${LOCALILLUMINATION_PLUGIN_XMLS})
  set_tests_properties(ParaView.HelpPages.SameAsQt5 PROPERTIES LABELS paraview TIMEOUT 60)
endif()

# Client-server: pvpython starts `mpiexec -np 2 pvserver` on a free port under
# the fixture's display, connects, and compares the server's render with its
# builtin one (TestPhongSurfaceClientServer.py). `file`: one file piece read on
# rank 0. `source`: ParaView's Sphere source, one piece per rank (its seams'
# points matched within Weighted Surface Normals' Seam Tolerance).
find_program(LOCALILLUMINATION_PVSERVER NAMES pvserver)
if(LOCALILLUMINATION_MPIEXEC AND LOCALILLUMINATION_PVSERVER)
  foreach(_li_mode IN ITEMS file source)
    set(_li_name ParaView.PhongSurfaceClientServer.${_li_mode})
    add_test(NAME ${_li_name}
      COMMAND ${LI_WITH_DISPLAY} ${LOCALILLUMINATION_PVPYTHON} --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/TestPhongSurfaceClientServer.py" ${_li_mode})
    set_tests_properties(${_li_name} PROPERTIES
      ENVIRONMENT "LOCALILLUMINATION_PLUGIN=${_li_plugin};LOCALILLUMINATION_SOURCE_DIR=${PROJECT_SOURCE_DIR};LOCALILLUMINATION_OUTPUT_DIR=${PROJECT_BINARY_DIR}/Testing/Images;LOCALILLUMINATION_MPIEXEC=${LOCALILLUMINATION_MPIEXEC};LOCALILLUMINATION_PVSERVER=${LOCALILLUMINATION_PVSERVER}"
      FIXTURES_REQUIRED Xvfb
      LABELS "paraview;mpi;client-server"
      PROCESSORS 2
      TIMEOUT 300)
  endforeach()
else()
  li_tests_left_out("mpiexec or pvserver not found: ParaView.PhongSurfaceClientServer skipped")
endif()

# The GUI smoke test: paraview --script=TestGuiSmoke.py --exit. The GUI exits 0
# when an exception escapes the script, so the test passes only when the last
# line is the script's "all checks passed". --dr: no user settings.
# Its own TMPDIR, where the help engine's collection and the registered
# .qch are looked for (LOCALILLUMINATION_HELP_PAGES_FROM).
find_program(LOCALILLUMINATION_PARAVIEW NAMES paraview)
if(LOCALILLUMINATION_PARAVIEW)
  set(_li_gui_tmp "${PROJECT_BINARY_DIR}/Testing/Temporary/GuiSmoke")
  file(MAKE_DIRECTORY "${_li_gui_tmp}")
  add_test(NAME ParaView.GuiSmoke
    COMMAND ${LI_WITH_DISPLAY} ${LOCALILLUMINATION_PARAVIEW} --dr
      "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestGuiSmoke.py" --exit)
  set_tests_properties(ParaView.GuiSmoke PROPERTIES
    ENVIRONMENT "LOCALILLUMINATION_PLUGIN=${_li_plugin};LOCALILLUMINATION_SOURCE_DIR=${PROJECT_SOURCE_DIR};LOCALILLUMINATION_OUTPUT_DIR=${PROJECT_BINARY_DIR}/Testing/Images;LOCALILLUMINATION_HELP_PAGES_FROM=${LOCALILLUMINATION_HELP_PAGES_FROM};TMPDIR=${_li_gui_tmp}"
    FIXTURES_REQUIRED Xvfb
    PASS_REGULAR_EXPRESSION "(^|\n)all checks passed[\r\n]*$"
    LABELS "paraview;gui"
    TIMEOUT 120)
else()
  li_tests_left_out("paraview (GUI) not found: ParaView.GuiSmoke skipped")
endif()

# The Python wrapping (Wrapping/Python): the classes from pvpython and pvbatch
# after LoadPlugin (no PYTHONPATH: the plugin puts the package on sys.path),
# a plain VTK pipeline in pvpython against the same scene rendered by C++, and
# what a plugin that cannot import the package gives (PythonImportOrder).
if(LOCALILLUMINATION_WRAP_PYTHON)
  add_executable(PythonSceneReference PythonSceneReference.cxx)
  target_link_libraries(PythonSceneReference PRIVATE LocalIllumination::Filters LocalIllumination::Rendering
    VTK::FiltersSources VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS PythonSceneReference MODULES VTK::RenderingOpenGL2)
  localillumination_warnings(PythonSceneReference)

  li_add_pvbatch_test(PythonClasses TestPythonClasses.py)
  foreach(_li_script IN ITEMS PythonClasses PythonPipeline PythonImportOrder)
    add_test(NAME ParaView.${_li_script}.pvpython
      COMMAND ${LI_WITH_DISPLAY} ${LOCALILLUMINATION_PVPYTHON} --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/Test${_li_script}.py")
    set_tests_properties(ParaView.${_li_script}.pvpython PROPERTIES
      ENVIRONMENT "LOCALILLUMINATION_PLUGIN=${_li_plugin};LOCALILLUMINATION_SOURCE_DIR=${PROJECT_SOURCE_DIR};LOCALILLUMINATION_OUTPUT_DIR=${PROJECT_BINARY_DIR}/Testing/Images;LOCALILLUMINATION_PYTHON_SCENE_REFERENCE=$<TARGET_FILE:PythonSceneReference>;LOCALILLUMINATION_PYTHON_RELATIVE_DIR=${LOCALILLUMINATION_PYTHON_FROM_PLUGIN}"
      FIXTURES_REQUIRED Xvfb LABELS "paraview;python" TIMEOUT 300)
  endforeach()
endif()
