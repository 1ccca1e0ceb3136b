# pvbatch TestPhongLobe.py: the plugin's "Phong Lobe" source through
# paraview.simple: the lobe's radius along r is Scale, (cos phi)^alpha elsewhere.
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.numpy_interface import dataset_adapter as dsa

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
failures = []

lobe = PhongLobe(LightDirection=[1.0, 0.0, 1.0], Normal=[0.0, 0.0, 1.0], Shininess=20.0, Scale=1.5)
lobe.ClipBelowSurface = 0
data = dsa.WrapDataObject(servermanager.Fetch(lobe))
r = [-math.sqrt(0.5), 0.0, math.sqrt(0.5)]
worst = 0.0
longest = 0.0
for p in data.Points:
    radius = math.sqrt(sum(c * c for c in p))
    longest = max(longest, radius)
    if radius > 1e-9:
        cos_phi = sum(p[k] * r[k] for k in range(3)) / radius
        worst = max(worst, abs(radius - 1.5 * max(0.0, cos_phi) ** 20))
print("Phong Lobe: worst radius error %.3g, longest %.15g (expected 1.5)" % (worst, longest))
if worst > 1e-12:
    failures.append("radius differs from 1.5 (cos phi)^20 by %g" % worst)
if abs(longest - 1.5) > 1e-12:
    failures.append("the lobe does not reach Scale along r")
reflection = data.FieldData["Reflection"][0]
if max(abs(reflection[k] - r[k]) for k in range(3)) > 1e-15:
    failures.append("Reflection field %s != %s" % (list(reflection), r))

for f in failures:
    print("FAIL:", f)
sys.stdout.flush()
os._exit(1 if failures else 0)
