# cmake -DBUILD=<build tree> -DSOURCE=<Testing/Consumer> -DREADME=<README.md> -DWORK=<dir> -DDISPLAY_FILE=<file>
#   [-DPYTHON=<pvpython or python3> -DPYTHON_DESTINATION=<site-packages under the prefix>
#    [-DPLUGIN=<plugin library under the prefix>]] -P RunConsumer.cmake
# Installs the build tree into WORK/prefix, then configures, builds and runs
# the consumer project against it: the README's own CMakeLists.txt and
# app.cxx (the fenced blocks after "<!-- Consumer.FindPackage: <file> -->"). With PYTHON (the Python wrapping built),
# runs consumer.py against the installed package too: with
# PYTHONPATH=<prefix>/<site-packages> (a VTK Python user), and with PLUGIN
# also without PYTHONPATH after LoadPlugin of the installed plugin (a
# ParaView user).
file(REMOVE_RECURSE "${WORK}")
file(READ "${README}" readme)
foreach(name IN ITEMS CMakeLists.txt app.cxx)
  string(FIND "${readme}" "<!-- Consumer.FindPackage: ${name} -->" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${README} has no block marked <!-- Consumer.FindPackage: ${name} -->")
  endif()
  string(SUBSTRING "${readme}" ${at} -1 rest)
  # The fenced block after the marker: from the line after ``` to the next ```.
  string(REGEX MATCH "\n```[a-z]*\n" fence "${rest}")
  string(FIND "${rest}" "${fence}" open)
  string(LENGTH "${fence}" fence_length)
  math(EXPR begin "${open} + ${fence_length}")
  string(SUBSTRING "${rest}" ${begin} -1 rest)
  string(FIND "${rest}" "\n```" close)
  string(SUBSTRING "${rest}" 0 ${close} code)
  file(WRITE "${WORK}/src/${name}" "${code}\n")
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${WORK}/prefix"
  OUTPUT_QUIET RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${WORK}/src" -B "${WORK}/build"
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
execute_process(COMMAND "${WORK}/build/app" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc)
  message(FATAL_ERROR "consumer failed: ${rc}")
endif()

if(NOT PYTHON)
  return()
endif()
set(ENV{LOCALILLUMINATION_PREFIX} "${WORK}/prefix")
unset(ENV{PV_PLUGIN_PATH})
set(runs pythonpath)
if(PLUGIN)
  list(APPEND runs plugin)
endif()
foreach(run IN LISTS runs)
  if(run STREQUAL "pythonpath")
    set(ENV{PYTHONPATH} "${WORK}/prefix/${PYTHON_DESTINATION}")
    set(args)
  else()
    unset(ENV{PYTHONPATH})
    set(args "${WORK}/prefix/${PLUGIN}")
  endif()
  set(offscreen)
  if(PLUGIN)
    set(offscreen --force-offscreen-rendering) # pvpython's option
  endif()
  execute_process(COMMAND "${PYTHON}" ${offscreen} "${SOURCE}/consumer.py" ${args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "consumer.py (${run}):\n${out}${err}")
  if(rc)
    message(FATAL_ERROR "consumer.py (${run}) failed: ${rc}")
  endif()
endforeach()
