# cmake -DBUILD=<build tree> -DSOURCE=<Testing/Consumer> -DWORK=<dir> -DDISPLAY_FILE=<file> -P RunConsumer.cmake
# Installs the build tree into WORK/prefix, then configures, builds and runs
# the consumer project against it.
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
