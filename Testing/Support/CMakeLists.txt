# Test support: the Xvfb fixture and the image comparison used by render tests.

# --- One Xvfb for the whole CTest run -------------------------------------
set(LI_XVFB_STATE_DIR "${PROJECT_BINARY_DIR}/Testing/Xvfb")
set(LI_WITH_DISPLAY "${CMAKE_CURRENT_SOURCE_DIR}/with-display.sh;${LI_XVFB_STATE_DIR}"
  CACHE INTERNAL "Runs a command with DISPLAY set to the fixture's Xvfb")
if(LOCALILLUMINATION_BUILD_TESTING)
  add_test(NAME Xvfb.Start COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/xvfb-start.sh" "${LI_XVFB_STATE_DIR}")
  set_tests_properties(Xvfb.Start PROPERTIES FIXTURES_SETUP Xvfb TIMEOUT 30)
  add_test(NAME Xvfb.Stop COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/xvfb-stop.sh" "${LI_XVFB_STATE_DIR}")
  set_tests_properties(Xvfb.Stop PROPERTIES FIXTURES_CLEANUP Xvfb TIMEOUT 30)
endif()

# li_add_gtest(<target> SOURCES ... LIBRARIES ... [DISPLAY] [VTK_MODULES ...])
# A GoogleTest executable whose tests are registered one by one. DISPLAY runs
# it (and its test discovery) through with-display.sh and requires the Xvfb
# fixture.
function(li_add_gtest target)
  cmake_parse_arguments(arg "DISPLAY" "" "SOURCES;LIBRARIES;VTK_MODULES;LABELS" ${ARGN})
  add_executable(${target} ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES} GTest::gtest GTest::gtest_main)
  localillumination_warnings(${target})
  if(arg_VTK_MODULES)
    vtk_module_autoinit(TARGETS ${target} MODULES ${arg_VTK_MODULES})
  endif()
  set(properties LABELS "${arg_LABELS}")
  if(arg_DISPLAY)
    set_target_properties(${target} PROPERTIES CROSSCOMPILING_EMULATOR "${LI_WITH_DISPLAY}")
    list(APPEND properties FIXTURES_REQUIRED Xvfb)
  endif()
  gtest_discover_tests(${target}
    TEST_PREFIX "${target}."
    DISCOVERY_TIMEOUT 60
    PROPERTIES ${properties})
endfunction()

# --- Header-only helpers of the filter tests (FilterEvents.h) -------------
add_library(LocalIlluminationTestHeaders INTERFACE)
target_include_directories(LocalIlluminationTestHeaders INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")

# --- Image comparison against baselines in Data/Baselines ----------------
find_package(LocalIlluminationOpenImageIO REQUIRED)
add_library(LocalIlluminationTesting STATIC
  ImageCompare.cxx
  RenderCapture.cxx)
target_include_directories(LocalIlluminationTesting PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(LocalIlluminationTesting
  PUBLIC OpenImageIO::OpenImageIO VTK::RenderingCore
  PRIVATE VTK::RenderingOpenGL2 VTK::CommonCore VTK::IOImage)
target_compile_definitions(LocalIlluminationTesting PRIVATE
  LI_BASELINE_DIR="${PROJECT_SOURCE_DIR}/Data/Baselines"
  LI_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/Testing/Images")
localillumination_warnings(LocalIlluminationTesting)
