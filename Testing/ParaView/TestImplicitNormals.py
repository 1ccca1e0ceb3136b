# pvbatch TestImplicitNormals.py: the plugin's "Implicit Normals" filter
# through paraview.simple, checked against the analytic sphere normal.
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.numpy_interface import dataset_adapter as dsa

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())

sphere = Sphere(Center=[1.0, -2.0, 0.5], Radius=2.0, ThetaResolution=64, PhiResolution=33)
normals = ImplicitNormals(Input=sphere)
normals.ImplicitFunction = "Sphere"
normals.ImplicitFunction.Center = [1.0, -2.0, 0.5]
normals.ImplicitFunction.Radius = 2.0
normals.UpdatePipeline()

data = dsa.WrapDataObject(servermanager.Fetch(normals))
n = data.PointData["Normals"]
p = data.Points
check(n is not None and len(n) == len(p), "Normals array present, one per point")
worst = 0.0
for i in range(len(p)):
    d = [p[i][0] - 1.0, p[i][1] + 2.0, p[i][2] - 0.5]
    length = math.sqrt(sum(c * c for c in d))
    dot = sum(n[i][k] * d[k] / length for k in range(3))
    cross = [n[i][1] * d[2] - n[i][2] * d[1], n[i][2] * d[0] - n[i][0] * d[2], n[i][0] * d[1] - n[i][1] * d[0]]
    angle = math.degrees(math.atan2(math.sqrt(sum(c * c for c in cross)) / length, dot))
    worst = max(worst, angle)
print("Implicit Normals on a sphere: worst angle %.3g degrees over %d points" % (worst, len(p)))
check(worst <= 1e-5, "worst angle %.3g degrees <= 1e-5" % worst)
check("Normals" in data.PointData.keys(), "Normals named 'Normals'")

normals.FlipNormals = 1
normals.UpdatePipeline()
flipped = dsa.WrapDataObject(servermanager.Fetch(normals)).PointData["Normals"]
check(abs(flipped[0][0] + n[0][0]) < 1e-6 and abs(flipped[0][2] + n[0][2]) < 1e-6, "FlipNormals reverses")


sys.stdout.flush()
os._exit(1 if failures else 0)
