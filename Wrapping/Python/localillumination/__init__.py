"""LocalIllumination in Python: the VTK classes of the local illumination
model, and the ParaView plugin's helpers.

    from localillumination import vtkSurfaceNormals, vtkPhongMapper

or module by module, as VTK's vtkmodules (one Python module per VTK module,
named by its library):

    from localillumination.modules.LocalIlluminationFilters import vtkSurfaceNormals
    from localillumination.modules.LocalIlluminationRendering import vtkPhongMapper

Importing the package imports the wrapped modules, which registers their
classes with VTK's Python layer: an object of one of these classes that comes
from C++ (a ParaView proxy's GetClientSideObject(), an algorithm's
GetInputAlgorithm()) then has its own class's methods, not only those of its
nearest wrapped base class. The modules that need ParaView
(LocalIlluminationRepresentations) are imported here only when ParaView's
Python is already loaded; import them by name otherwise. The ParaView plugin
imports this package when it loads in a process with Python (pvpython,
pvbatch, the GUI's Python shell), so that a proxy's client-side object has its
class from the start.

UseViewLighting (the plugin's helper, see _plugin) needs paraview.simple.
"""
import importlib as _importlib
import sys as _sys

from ._plugin import *  # noqa: F401,F403  (UseViewLighting)
from .modules import MODULES as _MODULES, PARAVIEW_MODULES as _PARAVIEW_MODULES


def _import_modules():
    classes = {}
    for name in _MODULES:
        if name in _PARAVIEW_MODULES and "paraview" not in _sys.modules:
            continue
        module = _importlib.import_module(".modules." + name, __name__)
        for key, value in vars(module).items():
            if not (key.startswith("vtk") and isinstance(value, type)):
                continue
            # VTK keeps the first Python class registered for a C++ class name:
            # an object of this class handed to Python before this import got
            # its nearest wrapped base class, which this name then stays.
            if value.__name__ != key:
                raise ImportError(
                    "localillumination: %s.%s is %s: an object of class %s reached Python before "
                    "this package was imported (import localillumination first, or load the plugin "
                    "with this package on sys.path)" % (module.__name__, key, value.__name__, key))
            classes[key] = value
    return classes


globals().update(_import_modules())
del _import_modules
