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

# Surface normals against VTK, VTK-m, Open3D and a plain loop (Scripts/benchmark.sh).
add_executable(BenchSurfaceNormals BenchSurfaceNormals.cxx)
target_link_libraries(BenchSurfaceNormals PRIVATE LocalIllumination::Core
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources)
target_compile_definitions(BenchSurfaceNormals PRIVATE
  LI_BENCH_BUNNY="${PROJECT_SOURCE_DIR}/Data/Meshes/bunny.vtk")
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

# vtkPhongMapper against VTK's default mapper, and per-vertex vs per-fragment
# error against the CPU twin. Renders: run under xvfb-run.
if(TARGET LocalIlluminationPhongAccuracy)
  add_executable(BenchPhongMapper BenchPhongMapper.cxx)
  target_link_libraries(BenchPhongMapper PRIVATE LocalIlluminationPhongAccuracy
    LocalIllumination::Rendering VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources
    VTK::CommonDataModel)
  localillumination_warnings(BenchPhongMapper)
  vtk_module_autoinit(TARGETS BenchPhongMapper MODULES VTK::RenderingOpenGL2)
endif()
