# The one place where the VTK versions this project builds against differ
# (VTK 9.1 without ParaView, ParaView 5.11's VTK 9.2, ParaView 5.13's VTK 9.3),
# decided at configure time from the VTK found, never from ParaView's version.
# Sets, for the modules and Filters/VTK/VtkCompatibility.h:
#   LOCALILLUMINATION_VTK_HAS_CHECK_ABORT   vtkAlgorithm::CheckAbort() exists
#       (VTK 9.2.20221xxx and later); before it a filter polls GetAbortExecute()
#   LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS  vtkCompositePolyDataMapper
#       renders through delegators (vtkOpenGLBatchedPolyDataMapper, VTK 9.3 and
#       later, where vtkCompositePolyDataMapper2 is deprecated); before it
#       vtkCompositePolyDataMapper2 and its vtkCompositeMapperHelper2
#   LOCALILLUMINATION_VTK_STATIC_CELL_LINKS  vtkPolyData::BuildLinks() makes
#       vtkStaticCellLinks, which list a point's cells in descending id order
#       (VTK 9.3 and later; before it vtkCellLinks, ascending): the order in
#       which vtkPolyDataNormals numbers the points it splits off
#   LOCALILLUMINATION_WRAP_PYTHON_HEADERS_ARGS  vtk_module_wrap_python's
#       HEADERS_DESTINATION (VTK 9.2 and later; VTK 9.1 has no such argument)
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)

cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_LIBRARIES VTK::CommonExecutionModel)
set(CMAKE_REQUIRED_QUIET ON)
check_cxx_source_compiles([[
#include <vtkAlgorithm.h>
bool Aborted(vtkAlgorithm* a) { return a->CheckAbort(); }
int main() { return 0; }
]] LOCALILLUMINATION_VTK_HAS_CHECK_ABORT)
cmake_pop_check_state()
if(NOT LOCALILLUMINATION_VTK_HAS_CHECK_ABORT)
  set(LOCALILLUMINATION_VTK_HAS_CHECK_ABORT 0)
endif()

cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_LIBRARIES VTK::RenderingOpenGL2)
set(CMAKE_REQUIRED_QUIET ON)
check_cxx_source_compiles([[
#include <vtkOpenGLBatchedPolyDataMapper.h>
#include <vtkOpenGLCompositePolyDataMapperDelegator.h>
int main() { return 0; }
]] LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS)
cmake_pop_check_state()
if(NOT LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS)
  set(LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS 0)
endif()

# A behaviour, not an API: no compile check can see it, so VTK's version decides.
if(VTK_VERSION VERSION_GREATER_EQUAL 9.3)
  set(LOCALILLUMINATION_VTK_STATIC_CELL_LINKS 1)
else()
  set(LOCALILLUMINATION_VTK_STATIC_CELL_LINKS 0)
endif()

if(VTK_VERSION VERSION_LESS 9.2)
  set(LOCALILLUMINATION_WRAP_PYTHON_HEADERS_ARGS)
else()
  set(LOCALILLUMINATION_WRAP_PYTHON_HEADERS_ARGS HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/LocalIllumination")
endif()

message(STATUS "LocalIllumination: VTK ${VTK_VERSION}: CheckAbort ${LOCALILLUMINATION_VTK_HAS_CHECK_ABORT}, "
  "composite mapper delegators ${LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS}, "
  "static cell links ${LOCALILLUMINATION_VTK_STATIC_CELL_LINKS}")
