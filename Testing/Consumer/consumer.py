# pvpython consumer.py [plugin] (run by RunConsumer.cmake): the installed package localillumination, as
# the README's Python example uses it. Without an argument it is found through
# PYTHONPATH (a VTK Python user); with the installed plugin's path, through the
# plugin (LoadPlugin puts the package on sys.path), and a proxy's client-side
# object is the wrapped class. LOCALILLUMINATION_PREFIX is the install prefix.
import os
import sys

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


prefix = os.path.realpath(os.environ["LOCALILLUMINATION_PREFIX"])
plugin = sys.argv[1] if len(sys.argv) > 1 else None
if plugin:
    from paraview import simple
    simple.LoadPlugin(plugin, remote=False)
    proxy = simple.WeightedSurfaceNormals(Input=simple.Sphere())
    obj = proxy.GetClientSideObject()

import numpy  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
import localillumination  # noqa: E402
from localillumination import vtkPhongMapper, vtkSurfaceNormals  # noqa: E402

print("localillumination from", localillumination.__file__)
check(os.path.realpath(localillumination.__file__).startswith(prefix + os.sep),
      "the package is the installed one (%s under %s)" % (localillumination.__file__, prefix))
for module in ("LocalIlluminationFilters", "LocalIlluminationRendering"):
    path = os.path.realpath(sys.modules["localillumination.modules." + module].__file__)
    check(path.startswith(prefix + os.sep), "%s is the installed one (%s)" % (module, path))

source = vtkSphereSource()
source.SetThetaResolution(32)
source.SetPhiResolution(16)
normals = vtkSurfaceNormals()
normals.SetInputConnection(source.GetOutputPort())
normals.SplittingOff()
normals.Update()
p = vtk_to_numpy(normals.GetOutput().GetPoints().GetData()).astype(numpy.float64)
n = vtk_to_numpy(normals.GetOutput().GetPointData().GetNormals()).astype(numpy.float64)
error = numpy.abs(n - p / numpy.linalg.norm(p, axis=1)[:, None]).max()
print("sphere normals against p/|p|: max %.2g" % error)
check(error < 1e-5, "sphere normals = p/|p| (max %.2g)" % error)
mapper = vtkPhongMapper()
mapper.GetSettings().SetShininess(500.0)
check(mapper.GetSettings().GetShininess() == 500.0, "vtkPhongMapper.SetShininess(500) reads back")

if plugin:
    check(type(obj) is vtkSurfaceNormals, "the Surface Normals proxy's object is %s (got %s)"
          % (vtkSurfaceNormals, type(obj)))
    proxy.FeatureAngle = 50.0
    proxy.UpdateVTKObjects()
    check(obj.GetFeatureAngle() == 50.0, "the proxy's Feature Angle reads back from the object")

print("%d checks failed" % len(failures) if failures else "all checks passed")
sys.stdout.flush()
os._exit(1 if failures else 0)
