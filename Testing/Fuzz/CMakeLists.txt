# Fuzz targets. Each target is one LLVMFuzzerTestOneInput:
#   FuzzPointNormals       li::FaceNormals, li::PointNormals (core)
#   FuzzPhongShading       li::ValidateLight/Material, li::PhongShading, li::Reflect (core)
#   FuzzReflectionField    li::ReflectionVectors, the reflection pass (core)
#   FuzzSurfaceNormals     vtkSurfaceNormals on decoded polydata
#   FuzzReflectionVectors  vtkReflectionVectors and vtkPhongShading with decoded lights
# With LOCALILLUMINATION_FUZZ (Clang) they link libFuzzer, and the whole
# project is built with coverage, ASan and UBSan (Scripts/fuzz.sh). In every
# build the same code is also linked to a replay main that runs the inputs in
# regressions/<target>/ under CTest: a hand-made seed of the target's main
# path (MakeSeeds.py writes them) and one file per past finding. Every target
# must have that folder, so that every target's replay is registered.
set(_li_fuzz_targets
  "FuzzPointNormals:LocalIllumination::Core"
  "FuzzPhongShading:LocalIllumination::Core"
  "FuzzReflectionField:LocalIllumination::Core"
  "FuzzSurfaceNormals:LocalIllumination::Filters,VTK::CommonDataModel"
  "FuzzReflectionVectors:LocalIllumination::Filters,VTK::RenderingCore,VTK::CommonDataModel")

foreach(_li_entry IN LISTS _li_fuzz_targets)
  string(FIND "${_li_entry}" ":" colon)
  string(SUBSTRING "${_li_entry}" 0 ${colon} target)
  math(EXPR colon "${colon} + 1")
  string(SUBSTRING "${_li_entry}" ${colon} -1 libraries)
  string(REPLACE "," ";" libraries "${libraries}")
  if(LOCALILLUMINATION_FUZZ)
    add_executable(${target} ${target}.cxx)
    target_link_libraries(${target} PRIVATE ${libraries})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    localillumination_warnings(${target})
  endif()
  add_executable(${target}Replay ${target}.cxx FuzzReplayMain.cxx)
  target_link_libraries(${target}Replay PRIVATE ${libraries})
  localillumination_warnings(${target}Replay)
  set(regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}")
  file(GLOB _li_inputs CONFIGURE_DEPENDS "${regressions}/*")
  if(NOT _li_inputs)
    message(FATAL_ERROR "${regressions} is missing or empty: every fuzz target needs at least a seed "
      "input (Testing/Fuzz/MakeSeeds.py), so that CTest replays it (Fuzz.${target}.Regressions)")
  endif()
  add_test(NAME Fuzz.${target}.Regressions COMMAND ${target}Replay ${_li_inputs})
  set_tests_properties(Fuzz.${target}.Regressions PROPERTIES LABELS "fuzz")
endforeach()
