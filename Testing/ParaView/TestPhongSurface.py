# pvbatch TestPhongSurface.py: the "Phong Surface" representation in a render
# view against a baseline; a light changed from Python changes the image; the
# Light proxy's specular colour survives a later diffuse change; a 5% tint and
# flipped normals fail the comparison with the baseline.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_testing  # noqa: E402
from li_testing import check, finish  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
out_dir = li_testing.OUTPUT_DIR
os.makedirs(out_dir, exist_ok=True)

sphere = Sphere(ThetaResolution=128, PhiResolution=64)
normals = WeightedSurfaceNormals(Input=sphere)
normals.Splitting = 0
normals.UpdatePipeline()
view = CreateRenderView()
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.15]
view.UseLight = 0
view.CameraPosition = [0.0, 0.0, 3.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
view.EnableRenderOnInteraction = 0

spot = AddLight(view=view)
spot.Coords = "Scene"
spot.Type = "Positional"
spot.Position = [1.5, 1.5, 2.0]
spot.FocalPoint = [0.0, 0.0, 0.0]
spot.ConeAngle = 20.0
spot.SpotExponent = 4.0
spot.DiffuseColor = [1.0, 0.8, 0.6]
spot.SpecularColor = [0.6, 0.8, 1.0]
spot.Attenuation = [1.0, 0.1, 0.0]
distant = AddLight(view=view)
distant.Coords = "Scene"
distant.Position = [-1.0, 0.5, 1.0]
distant.Intensity = 0.4
distant.AmbientColor = [0.1, 0.1, 0.1]

display = Show(normals, view)
display.ColorArrayName = ["POINTS", ""]
display.Representation = "Phong Surface"
display.DiffuseColor = [0.9, 0.6, 0.3]
display.AmbientColor = [0.9, 0.6, 0.3]
display.Ambient = 0.5
display.Specular = 0.8
display.PhongShininess = 200.0
display.UseGlobalAmbient = 1
display.GlobalAmbient = [0.05, 0.05, 0.1]


def shot(name):
    return li_testing.screenshot(view, name)


base = shot("ParaView_PhongSurface.actual")
li_testing.compare_with_baseline(base, "ParaView_PhongSurface")
reference = li_testing.read_png(base)

# A light changed from Python changes the image.
spot.DiffuseColor = [0.6, 1.0, 0.6]
changed = li_testing.read_png(shot("ParaView_PhongSurface.green"))
passed, message = li_testing.compare_images(changed, reference)
print("light colour changed:", message)
check(not passed, "changing the spot light's colour changes the image")

# The specular colour survives the diffuse change (ParaView's SetColor
# overwrites vtkLight::SpecularColor; the plugin keeps the user's choice):
# back to the first diffuse colour, the image is the baseline again.
spot.DiffuseColor = [1.0, 0.8, 0.6]
passed, message = li_testing.compare_images(li_testing.read_png(shot("ParaView_PhongSurface.again")), reference)
print("diffuse colour restored:", message)
check(passed, "the specular colour survives a diffuse change: " + message)

# Small wrong changes fail the same comparison with the baseline.
li_testing.check_wrong_renders_fail("ParaView_PhongSurface", view, normals, display)

del view
finish()
