# cmake -DBUILD=<build tree> -DSOURCE=<Testing/Consumer> -DWORK=<dir> -DDISPLAY_FILE=<file>
#   [-DPVPYTHON=<pvpython> -DPYTHON_DESTINATION=<site-packages under the prefix>
#    -DPLUGIN=<plugin library under the prefix>] -P RunConsumer.cmake
# Installs the build tree into WORK/prefix, then configures, builds and runs
# the consumer project against it. With PVPYTHON (the Python wrapping built),
# runs consumer.py against the installed package too, twice: with
# PYTHONPATH=<prefix>/<site-packages> (a VTK Python user), and without
# PYTHONPATH after LoadPlugin of the installed plugin (a ParaView user).
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${WORK}/prefix"
  OUTPUT_QUIET RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}/build"
  -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "configure failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/build" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "build failed:\n${out}\n${err}")
endif()
# The consumer renders offscreen: on the fixture's Xvfb.
if(DISPLAY_FILE AND EXISTS "${DISPLAY_FILE}")
  file(READ "${DISPLAY_FILE}" display)
  string(STRIP "${display}" display)
  set(ENV{DISPLAY} ":${display}")
endif()
execute_process(COMMAND "${WORK}/build/consumer" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc)
  message(FATAL_ERROR "consumer failed: ${rc}")
endif()

if(NOT PVPYTHON)
  return()
endif()
set(ENV{LOCALILLUMINATION_PREFIX} "${WORK}/prefix")
unset(ENV{PV_PLUGIN_PATH})
foreach(run IN ITEMS pythonpath plugin)
  if(run STREQUAL "pythonpath")
    set(ENV{PYTHONPATH} "${WORK}/prefix/${PYTHON_DESTINATION}")
    set(args)
  else()
    unset(ENV{PYTHONPATH})
    set(args "${WORK}/prefix/${PLUGIN}")
  endif()
  execute_process(COMMAND "${PVPYTHON}" --force-offscreen-rendering "${SOURCE}/consumer.py" ${args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "consumer.py (${run}):\n${out}${err}")
  if(rc)
    message(FATAL_ERROR "consumer.py (${run}) failed: ${rc}")
  endif()
endforeach()
