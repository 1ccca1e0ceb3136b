# Test suites. Everything runs under CTest; render tests share one Xvfb that a
# CTest fixture starts and stops, so `ctest` works from a shell with no display.
include(GoogleTest)
find_package(GTest REQUIRED)

# li_tests_left_out(<why>): some tests cannot be registered because a tool is
# missing. A STATUS line, or with LOCALILLUMINATION_REQUIRE_ALL_TESTS (CI) a
# failed configure, so that no test vanishes from a CI run.
function(li_tests_left_out why)
  if(LOCALILLUMINATION_REQUIRE_ALL_TESTS)
    message(FATAL_ERROR "${why}, and LOCALILLUMINATION_REQUIRE_ALL_TESTS is ON (Scripts/setup.sh installs every tool)")
  endif()
  message(STATUS "${why}")
endfunction()

add_subdirectory(Support)

if(LOCALILLUMINATION_BUILD_TESTING)
  add_subdirectory(Core)
  add_subdirectory(Filters)
  add_subdirectory(IO)
  add_subdirectory(Rendering)
  add_subdirectory(Demo)
  add_subdirectory(Fuzz)
  if(LOCALILLUMINATION_BUILD_PLUGIN)
    add_subdirectory(ParaView)
  endif()
endif()
if(LOCALILLUMINATION_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()

# Formatting is part of the contract: clang-format with the repository's
# .clang-format must leave every source unchanged. One version decides the
# formatting, clang-format 14 (Debian 12's): other versions format some
# constructs differently, so where only another one is found (Debian 13 has
# 17 to 19) the test is registered but skipped, and says why.
set(LOCALILLUMINATION_CLANG_FORMAT_VERSION 14)
find_program(CLANG_FORMAT_EXECUTABLE NAMES clang-format-${LOCALILLUMINATION_CLANG_FORMAT_VERSION} clang-format)
set(_li_clang_format_version "")
if(CLANG_FORMAT_EXECUTABLE)
  execute_process(COMMAND ${CLANG_FORMAT_EXECUTABLE} --version OUTPUT_VARIABLE _li_clang_format_output
    ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REGEX MATCH "version ([0-9]+)" _li_match "${_li_clang_format_output}")
  set(_li_clang_format_version "${CMAKE_MATCH_1}")
endif()
if(LOCALILLUMINATION_BUILD_TESTING AND NOT CLANG_FORMAT_EXECUTABLE)
  li_tests_left_out("clang-format not found: Format.ClangFormat skipped")
elseif(LOCALILLUMINATION_BUILD_TESTING AND
    NOT _li_clang_format_version STREQUAL LOCALILLUMINATION_CLANG_FORMAT_VERSION)
  set(_li_skip "Format.ClangFormat skipped: the formatting is decided by clang-format ${LOCALILLUMINATION_CLANG_FORMAT_VERSION} (Debian 12), this machine has ${_li_clang_format_version} (${CLANG_FORMAT_EXECUTABLE})")
  message(STATUS "${_li_skip}")
  add_test(NAME Format.ClangFormat
    COMMAND ${CMAKE_COMMAND} -E echo "${_li_skip}")
  set_tests_properties(Format.ClangFormat PROPERTIES LABELS format SKIP_REGULAR_EXPRESSION "skipped")
elseif(LOCALILLUMINATION_BUILD_TESTING)
  file(GLOB_RECURSE _li_sources CONFIGURE_DEPENDS
    "${PROJECT_SOURCE_DIR}/Filters/*.h" "${PROJECT_SOURCE_DIR}/Filters/*.cxx"
    "${PROJECT_SOURCE_DIR}/Plugin/*.h" "${PROJECT_SOURCE_DIR}/Plugin/*.cxx"
    "${PROJECT_SOURCE_DIR}/Testing/*.h" "${PROJECT_SOURCE_DIR}/Testing/*.cxx")
  add_test(NAME Format.ClangFormat
    COMMAND ${CLANG_FORMAT_EXECUTABLE} --dry-run --Werror ${_li_sources}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(Format.ClangFormat PROPERTIES LABELS format)
endif()

# find_package(LocalIllumination) from an installed tree, as a VTK C++ user;
# with the Python wrapping and the plugin, the installed package from pvpython
# too (with PYTHONPATH, and after LoadPlugin of the installed plugin without it).
if(LOCALILLUMINATION_BUILD_TESTING)
  set(_li_consumer_python)
  if(LOCALILLUMINATION_WRAP_PYTHON AND LOCALILLUMINATION_BUILD_PLUGIN)
    find_program(LOCALILLUMINATION_PVPYTHON NAMES pvpython REQUIRED)
    set(_li_consumer_python -DPYTHON=${LOCALILLUMINATION_PVPYTHON}
      -DPYTHON_DESTINATION=${LOCALILLUMINATION_PYTHON_DESTINATION}
      -DPLUGIN=${LOCALILLUMINATION_PLUGIN_SUBDIR}/LocalIllumination.so)
  elseif(LOCALILLUMINATION_WRAP_PYTHON)
    # A VTK Python user without ParaView: the Python the VTK was wrapped for.
    set(_li_consumer_python -DPYTHON=${Python3_EXECUTABLE}
      -DPYTHON_DESTINATION=${LOCALILLUMINATION_PYTHON_DESTINATION})
  endif()
  add_test(NAME Consumer.FindPackage
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/Consumer
      -DREADME=${PROJECT_SOURCE_DIR}/README.md
      -DWORK=${PROJECT_BINARY_DIR}/Testing/Consumer -DDISPLAY_FILE=${PROJECT_BINARY_DIR}/Testing/Xvfb/display
      ${_li_consumer_python} -P ${CMAKE_CURRENT_SOURCE_DIR}/Consumer/RunConsumer.cmake)
  set_tests_properties(Consumer.FindPackage PROPERTIES LABELS consumer TIMEOUT 600 FIXTURES_REQUIRED Xvfb)
endif()
