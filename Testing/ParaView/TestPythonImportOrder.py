# pvpython TestPythonImportOrder.py: why the plugin imports the package
# localillumination when it loads, and what happens without it. A copy of the
# plugin's library in a folder of its own does not find the package (it looks
# relative to its own location), so it warns and imports nothing; a Surface
# Normals proxy's client-side object then reaches Python as the nearest wrapped
# base class, and a later import of the package raises an ImportError that
# says so, instead of handing out that base class as vtkSurfaceNormals.
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from li_testing import OUTPUT_DIR, check, finish  # noqa: E402

from paraview import simple  # noqa: E402

plugin = os.environ["LOCALILLUMINATION_PLUGIN"]
alone = os.path.join(OUTPUT_DIR, "PythonImportOrder")
shutil.rmtree(alone, ignore_errors=True)
os.makedirs(alone)
copy = os.path.join(alone, os.path.basename(plugin))
shutil.copyfile(plugin, copy)
simple.LoadPlugin(copy, remote=False)
check("localillumination" not in sys.modules, "the plugin's copy did not import the package")

obj = simple.WeightedSurfaceNormals(Input=simple.Sphere()).GetClientSideObject()
print("client-side object before the import:", type(obj).__name__)
check(type(obj).__name__ == "vtkPassInputTypeAlgorithm" and not hasattr(obj, "GetFeatureAngle"),
      "without the import the object is its nearest wrapped base class (got %s)" % type(obj).__name__)

# The package of the build tree, as the real plugin finds it.
relative = os.environ["LOCALILLUMINATION_PYTHON_RELATIVE_DIR"]
sys.path.append(os.path.normpath(os.path.join(os.path.dirname(plugin), relative)))
try:
    import localillumination  # noqa: F401
    check(False, "importing the package after the object reached Python raises ImportError")
except ImportError as error:
    print("ImportError:", error)
    check("vtkSurfaceNormals" in str(error) and "before this package was imported" in str(error),
          "the ImportError names the class and the cause (%s)" % error)

finish()
