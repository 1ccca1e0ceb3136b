// A deliberately wrong core header: CheckVtkFree.cmake must reject it.
#include "vtkObject.h"
