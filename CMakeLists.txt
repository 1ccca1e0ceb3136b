cmake_minimum_required(VERSION 3.16)
project(LocalIllumination VERSION 0.1 LANGUAGES C CXX)

# The local illumination model as a VTK module set and a ParaView 5.11 plugin:
#   Filters/Core       LocalIllumination::Core     the math, VTK-free (C++17 + GLM)
#   Filters/VTK        LocalIllumination::Filters  VTK filters, thin adapters over the core
#   Filters/IO         LocalIllumination::IO       the OpenImageIO image reader
#   Plugin/            LocalIllumination::Rendering and the ParaView plugin
#   Testing/           unit, render, ParaView and benchmark suites
#   Data/              meshes and baseline images

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries (as VTK and ParaView plugins expect)" ON)
option(LOCALILLUMINATION_BUILD_PLUGIN "Build the ParaView plugin (finds ParaView 5.11 and its VTK)" ON)
option(LOCALILLUMINATION_BUILD_TESTING "Build the unit, render and ParaView tests" ON)
option(LOCALILLUMINATION_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(LOCALILLUMINATION_REQUIRE_ALL_TESTS
  "Fail the configure when a tool that some tests need is missing, instead of leaving those tests out (CI)" OFF)
option(LOCALILLUMINATION_SANITIZE "Build the project's code with AddressSanitizer and UndefinedBehaviorSanitizer (no recovery)" OFF)
option(LOCALILLUMINATION_FUZZ "Build the libFuzzer targets of Testing/Fuzz (Clang; implies LOCALILLUMINATION_SANITIZE)" OFF)
if(LOCALILLUMINATION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LOCALILLUMINATION_FUZZ needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(LOCALILLUMINATION_SANITIZE ON CACHE BOOL "" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")
include(LocalIlluminationWarnings)
include(GNUInstallDirs)

# An installed tree finds its own libraries wherever it is installed: each
# library looks beside itself (ParaView's VTK sets this for its modules,
# a plain VTK does not). Wrapping/Python adds the Python modules' way back.
if(NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN")
endif()

find_package(glm REQUIRED)

set(_li_vtk_components CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 IOImage InteractionStyle)
if(LOCALILLUMINATION_BUILD_PLUGIN)
  # ParaView's config needs Python found first (VTK::Python), and a component
  # list: a bare find_package(ParaView) asks for Qt5 development files.
  find_package(Python3 COMPONENTS Interpreter Development)
  # Debian 13's ParaView 5.13: its VTK's targets link hdf5::hdf5 and
  # NetCDF::NetCDF, but its config finds neither when only RemotingViews is
  # requested. Provide them (nothing happens where they are absent or
  # already defined, as with ParaView 5.11).
  if(NOT TARGET hdf5::hdf5)
    find_package(HDF5 QUIET COMPONENTS C HL)
  endif()
  if(NOT TARGET NetCDF::NetCDF)
    find_package(netCDF CONFIG QUIET)
    if(TARGET netCDF::netcdf)
      add_library(NetCDF::NetCDF INTERFACE IMPORTED)
      target_link_libraries(NetCDF::NetCDF INTERFACE netCDF::netcdf)
    endif()
  endif()
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
  # Who makes the plugin's help pages (Plugin/ParaView/CMakeLists.txt):
  # ParaView under Qt 5, the plugin itself under Qt 6 (Plugin/ParaView/Help),
  # with Qt 6's Help and qhelpgenerator, and linking ParaView's pqCore and
  # pqComponents, whose imported targets lead to Qt 6's targets and, through
  # ParaView's VTK (VTK::libxml2, VTK::vtkxdmfcore), to LibXml2::LibXml2 and
  # Boost::boost, which ParaView's config does not find when only
  # RemotingViews is requested. Found here, beside those imported targets.
  set(LOCALILLUMINATION_HELP_PAGES_FROM paraview)
  if(PARAVIEW_USE_QT AND DEFINED PARAVIEW_QT_MAJOR_VERSION AND PARAVIEW_QT_MAJOR_VERSION VERSION_GREATER 5)
    set(LOCALILLUMINATION_HELP_PAGES_FROM localillumination)
    find_package(Qt6 COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Help Tools)
    if(NOT Qt6_FOUND OR NOT TARGET Qt6::qhelpgenerator)
      message(FATAL_ERROR
        "The plugin's help pages under Qt 6 need Qt 6 Help and qhelpgenerator (Debian: qt6-tools-dev and "
        "qt6-documentation-tools, from Scripts/setup.sh)")
    endif()
    if(NOT TARGET LibXml2::LibXml2)
      find_package(LibXml2 REQUIRED)
    endif()
    if(NOT TARGET Boost::boost)
      find_package(Boost CONFIG REQUIRED)
    endif()
  endif()
  find_package(VTK REQUIRED COMPONENTS ${_li_vtk_components})
else()
  find_package(VTK REQUIRED COMPONENTS ${_li_vtk_components})
endif()
include(LocalIlluminationVtkCompatibility)

# The VTK-free core.
add_subdirectory(Filters/Core)

# The VTK modules: filters, the Phong mapper, and (with ParaView) the
# representation module of the plugin.
set(_li_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/VTK/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/IO/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/Rendering/vtk.module")
set(_li_requested_modules LocalIllumination::Filters LocalIllumination::IO LocalIllumination::Rendering)
if(LOCALILLUMINATION_BUILD_PLUGIN)
  list(APPEND _li_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/ParaView/Representations/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/ParaView/IO/vtk.module")
  list(APPEND _li_requested_modules LocalIllumination::Representations LocalIllumination::ParaViewIO)
endif()
vtk_module_scan(
  MODULE_FILES ${_li_module_files}
  REQUEST_MODULES ${_li_requested_modules}
  PROVIDES_MODULES _li_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${_li_modules}
  INSTALL_EXPORT LocalIlluminationTargets
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/LocalIllumination"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/LocalIllumination"
  VERSION "${PROJECT_VERSION}")

# Python: every module above wrapped with vtk_module_wrap_python into the
# package localillumination (Wrapping/Python; a module added to the scan is
# wrapped with it), when the VTK found has Python wrapping.
if(VTK_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore AND NOT TARGET Python3::Module)
  find_package(Python3 COMPONENTS Interpreter Development.Module) # VTK::Python needs it (found above with ParaView)
endif()
if(VTK_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore AND TARGET Python3::Module)
  option(LOCALILLUMINATION_WRAP_PYTHON "Wrap the modules for Python (package localillumination)" ON)
else()
  set(LOCALILLUMINATION_WRAP_PYTHON OFF)
endif()
if(LOCALILLUMINATION_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif()

# find_package(LocalIllumination) after install.
include(CMakePackageConfigHelpers)
if(LOCALILLUMINATION_BUILD_PLUGIN)
  set(LOCALILLUMINATION_PLUGIN_SUBDIR
    "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/LocalIllumination")
endif()
string(REPLACE ";" " " LOCALILLUMINATION_VTK_COMPONENTS "CommonCore;CommonDataModel;CommonExecutionModel;IOImage;RenderingCore;RenderingOpenGL2")
set(LOCALILLUMINATION_CONFIG_PYTHONPATH "")
if(LOCALILLUMINATION_WRAP_PYTHON)
  set(LOCALILLUMINATION_CONFIG_PYTHONPATH "\${PACKAGE_PREFIX_DIR}/${LOCALILLUMINATION_PYTHON_DESTINATION}")
endif()
if(LOCALILLUMINATION_WRAP_PYTHON AND LOCALILLUMINATION_BUILD_PLUGIN)
  # site-packages relative to the plugin's directory, the same in the build
  # tree and under an install prefix: where the plugin finds the package.
  file(RELATIVE_PATH LOCALILLUMINATION_PYTHON_FROM_PLUGIN "/${LOCALILLUMINATION_PLUGIN_SUBDIR}"
    "/${LOCALILLUMINATION_PYTHON_DESTINATION}")
endif()
configure_package_config_file(CMake/LocalIlluminationConfig.cmake.in
  "${PROJECT_BINARY_DIR}/LocalIlluminationConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/LocalIllumination")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/LocalIlluminationConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/LocalIlluminationConfig.cmake"
  "${PROJECT_BINARY_DIR}/LocalIlluminationConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/LocalIllumination")

# The ParaView plugin (Plugin/ParaView): XML proxies over the modules above.
if(LOCALILLUMINATION_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/ParaView/paraview.plugin"
    PROVIDES_PLUGINS _li_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS ${_li_plugins}
    TARGET LocalIlluminationParaViewPlugins
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    INSTALL_EXPORT LocalIlluminationPluginTargets
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/LocalIllumination")
  set(LOCALILLUMINATION_PLUGIN_DIR
    "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    CACHE INTERNAL "Where the built plugin lives (for PV_PLUGIN_PATH)")
endif()

if(LOCALILLUMINATION_BUILD_TESTING OR LOCALILLUMINATION_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(Testing)
endif()
