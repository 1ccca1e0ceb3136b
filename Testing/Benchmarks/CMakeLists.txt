# Benchmarks (Google Benchmark). Not tests: run them with Scripts/benchmark.sh.
find_package(benchmark REQUIRED)
add_executable(BenchPhongShading BenchPhongShading.cxx)
target_link_libraries(BenchPhongShading PRIVATE LocalIllumination::Core benchmark::benchmark)
localillumination_warnings(BenchPhongShading)

# vtkReflectionVectors and vtkPhongShading against a triad memory floor.
add_executable(BenchReflectionVectors BenchReflectionVectors.cxx)
target_link_libraries(BenchReflectionVectors PRIVATE LocalIllumination::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore benchmark::benchmark)
localillumination_warnings(BenchReflectionVectors)

# Surface normals against VTK, VTK-m, Open3D and a plain loop, and the
# filter's defaults against VTK 9.1 on CGAL's meshes (Scripts/benchmark.sh).
add_executable(BenchSurfaceNormals BenchSurfaceNormals.cxx)
target_link_libraries(BenchSurfaceNormals PRIVATE LocalIllumination::Core LocalIllumination::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources)
target_compile_definitions(BenchSurfaceNormals PRIVATE
  LI_BENCH_BUNNY="${PROJECT_SOURCE_DIR}/Data/Meshes/bunny.vtk"
  LI_BENCH_MESHES="${CMAKE_CURRENT_BINARY_DIR}/meshes")
if(TARGET VTK::AcceleratorsVTKmFilters)
  target_link_libraries(BenchSurfaceNormals PRIVATE VTK::AcceleratorsVTKmFilters)
  target_compile_definitions(BenchSurfaceNormals PRIVATE LI_BENCH_HAVE_VTKM)
endif()
localillumination_warnings(BenchSurfaceNormals)
vtk_module_autoinit(TARGETS BenchSurfaceNormals MODULES VTK::FiltersCore)
# Debian's libOpen3D links VTK 9.1: it runs in a process of its own.
find_package(Open3D QUIET)
if(Open3D_FOUND)
  add_executable(BenchSurfaceNormalsOpen3D BenchSurfaceNormalsOpen3D.cxx)
  target_link_libraries(BenchSurfaceNormalsOpen3D PRIVATE Open3D::Open3D glm::glm)
  localillumination_warnings(BenchSurfaceNormalsOpen3D)
  target_compile_definitions(BenchSurfaceNormals PRIVATE
    LI_BENCH_OPEN3D="$<TARGET_FILE:BenchSurfaceNormalsOpen3D>")
  add_dependencies(BenchSurfaceNormals BenchSurfaceNormalsOpen3D)
endif()

# Debian's optimized VTK 9.1 (libvtk9.1, TBB backend) as a peer of the
# defaults section, in a process of its own: it cannot share one with
# ParaView's VTK 9.2. libvtk9-dev conflicts with paraview-dev, so its headers
# are unpacked (apt-get download + dpkg -x, Scripts/benchmark.sh) into the
# build tree and the runtime's .so.1 files are linked by path; no VTK target.
set(LOCALILLUMINATION_VTK91_INCLUDE_DIR "${CMAKE_BINARY_DIR}/_deps/libvtk9-dev/usr/include/vtk-9.1"
  CACHE PATH "Headers of VTK 9.1 (libvtk9-dev unpacked) for the BenchSurfaceNormalsVTK91 peer")
set(_li_vtk91_libs)
set(_li_vtk91_missing)
foreach(_li_lib FiltersCore CommonExecutionModel CommonDataModel CommonCore CommonMath CommonMisc
    CommonSystem CommonTransforms sys)
  find_file(LOCALILLUMINATION_VTK91_${_li_lib} libvtk${_li_lib}-9.1.so.1
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib NO_DEFAULT_PATH)
  if(LOCALILLUMINATION_VTK91_${_li_lib})
    list(APPEND _li_vtk91_libs "${LOCALILLUMINATION_VTK91_${_li_lib}}")
  else()
    set(_li_vtk91_missing "libvtk${_li_lib}-9.1.so.1 (package libvtk9.1)")
  endif()
endforeach()
if(NOT EXISTS "${LOCALILLUMINATION_VTK91_INCLUDE_DIR}/vtkPolyDataNormals.h")
  set(_li_vtk91_missing "${LOCALILLUMINATION_VTK91_INCLUDE_DIR}/vtkPolyDataNormals.h (libvtk9-dev unpacked)")
elseif(NOT EXISTS /usr/include/tbb/tbb.h AND NOT EXISTS /usr/include/oneapi/tbb.h)
  set(_li_vtk91_missing "the TBB headers (package libtbb-dev)")
endif()
if(_li_vtk91_missing)
  message(STATUS "BenchSurfaceNormalsVTK91 skipped: no ${_li_vtk91_missing}; Scripts/benchmark.sh installs it")
else()
  find_package(Threads REQUIRED)
  add_executable(BenchSurfaceNormalsVTK91 BenchSurfaceNormalsVTK91.cxx)
  target_include_directories(BenchSurfaceNormalsVTK91 SYSTEM PRIVATE "${LOCALILLUMINATION_VTK91_INCLUDE_DIR}")
  # glm::glm is header-only and VTK-free.
  target_link_libraries(BenchSurfaceNormalsVTK91 PRIVATE ${_li_vtk91_libs} glm::glm Threads::Threads)
  target_compile_options(BenchSurfaceNormalsVTK91 PRIVATE -O2)
  localillumination_warnings(BenchSurfaceNormalsVTK91)
  target_compile_definitions(BenchSurfaceNormals PRIVATE
    LI_BENCH_VTK91="$<TARGET_FILE:BenchSurfaceNormalsVTK91>")
  add_dependencies(BenchSurfaceNormals BenchSurfaceNormalsVTK91)
  message(STATUS "BenchSurfaceNormalsVTK91: VTK 9.1 headers in ${LOCALILLUMINATION_VTK91_INCLUDE_DIR}")
endif()

# vtkPhongMapper against VTK's default mapper, and per-vertex vs per-fragment
# error against the CPU twin. Renders: run under xvfb-run.
if(TARGET LocalIlluminationPhongAccuracy)
  add_executable(BenchPhongMapper BenchPhongMapper.cxx)
  target_link_libraries(BenchPhongMapper PRIVATE LocalIlluminationPhongAccuracy
    LocalIllumination::Rendering LocalIllumination::Filters LocalIllumination::IO VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources
    VTK::CommonDataModel)
  # The product's GLSL sections (li::vtk::GlslSection, Plugin/Rendering/PhongShaderSource.h).
  target_include_directories(BenchPhongMapper PRIVATE "${PROJECT_SOURCE_DIR}/Plugin/Rendering")
  localillumination_warnings(BenchPhongMapper)
  vtk_module_autoinit(TARGETS BenchPhongMapper MODULES VTK::RenderingOpenGL2)
endif()
