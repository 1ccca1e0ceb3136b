# pvbatch TestLightSpecularColor.py: a light's highlights keep the light's
# colour until the user sets a Specular Color. With the plugin's light fields
# untouched, Phong Surface equals ParaView's Surface (max 1/255 per channel)
# for distant, point and spot lights and two coloured lights, made with
# AddLight(view=...) (the Light Inspector's proxy) and with CreateLight() from
# Python; the old behaviour (a white specular colour that wins) fails that
# comparison; while the switch is off Specular Color reads the light's colour,
# and setting another colour (white, the default, included) turns Separate
# Specular Color on, setting the colour in use does not; the
# colour survives a Diffuse Color change; unsetting it follows the light again;
# a state saved before the switch existed (SpecularColorBeforeSwitch.pvsm, saved
# by the plugin of commit 1149f8a: an orange scene light with Specular Color
# (0.2, 0.4, 1)) keeps its Specular Color; a new state keeps the switch off.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_testing  # noqa: E402
from li_testing import check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
out_dir = li_testing.OUTPUT_DIR
os.makedirs(out_dir, exist_ok=True)
ORANGE = [1.0, 0.6, 0.2]
MAX_DIFFERENCE = 1  # in 1/255

sphere = Sphere(ThetaResolution=128, PhiResolution=64)
normals = WeightedSurfaceNormals(Input=sphere)
normals.Splitting = 0
view = CreateRenderView()
view.ViewSize = li_testing.SCREENSHOT_SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.UseLight = 0
view.EnableRenderOnInteraction = 0
display = Show(normals, view)
display.ColorArrayName = ["POINTS", ""]
display.Specular = 0.6
display.SpecularPower = 40.0
Render(view)
view.CameraPosition = [0.0, 0.0, 3.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0


def render(stem, representation):
    display.Representation = representation
    return li_testing.read_png(li_testing.screenshot(view, "ParaView_LightSpecularColor." + stem))


def phong_equals_surface(stem):
    """(equal, max difference in 1/255) of Phong Surface and Surface."""
    surface = render(stem + ".surface", "Surface")
    phong = render(stem + ".phong", "Phong Surface")
    difference = float(numpy.abs(surface - phong).max()) * 255
    lit = int(numpy.count_nonzero(surface.max(axis=2) > 0.02))
    print("%s: Phong Surface vs Surface max %.1f/255 (%d lit pixels)" % (stem, difference, lit))
    check(lit > 0.05 * surface.shape[0] * surface.shape[1], stem + ": the sphere is lit")
    return difference <= MAX_DIFFERENCE + 1e-6, difference


def set_lights(lights):
    view.AdditionalLights = lights


def scene_light(light, positional, cone=30.0, color=ORANGE, intensity=1.0):
    light.Coords = "Scene"
    light.Type = "Positional" if positional else "Directional"
    light.Position = [1.5, 1.0, 2.5]
    light.FocalPoint = [0.0, 0.0, 0.0]
    light.ConeAngle = cone
    light.DiffuseColor = color
    light.Intensity = intensity
    return light


# The Light Inspector's proxy (AddLight) and a light made from Python.
inspector = AddLight(view=view)
python_light = CreateLight()
scenes = [
    ("distant", lambda: [scene_light(inspector, False)]),
    ("point", lambda: [scene_light(inspector, True, cone=90.0)]),
    ("spot", lambda: [scene_light(inspector, True, cone=6.0)]),  # the cone edge crosses the sphere
    ("python-distant", lambda: [scene_light(python_light, False, color=[0.3, 0.7, 1.0])]),
    ("python-spot", lambda: [scene_light(python_light, True, cone=40.0, color=[0.3, 0.7, 1.0])]),
    ("two-lights", lambda: [scene_light(inspector, True, cone=90.0, intensity=0.7),
                            scene_light(python_light, False, color=[0.3, 0.7, 1.0], intensity=0.6)]),
]
for stem, make in scenes:
    set_lights(make())
    if stem == "two-lights":
        python_light.Position = [-1.0, 0.5, 2.0]
    equal, difference = phong_equals_surface(stem)
    check(equal, "%s: Phong Surface differs from Surface by %.0f/255 with the plugin's light fields untouched"
          % (stem, difference))

# While the switch is off, Specular Color reads the colour in use, the
# light's; setting another colour, white included (the property's default),
# turns the switch on and is the colour used.
set_lights([scene_light(inspector, False)])
check(inspector.SeparateSpecularColor == 0 and numpy.allclose(list(inspector.SpecularColor), ORANGE),
      "switch off: Specular Color reads the light's colour (%s)" % list(inspector.SpecularColor))
inspector.SpecularColor = [1.0, 1.0, 1.0]
check(inspector.SeparateSpecularColor == 1, "setting Specular Color to white turns Separate Specular Color on")
check(numpy.allclose(inspector.GetClientSideObject().GetSpecularColor(), [1.0, 1.0, 1.0]),
      "the white Specular Color set is the light's (%s)" % (inspector.GetClientSideObject().GetSpecularColor(),))
inspector.SeparateSpecularColor = 0
inspector.SpecularColor = list(ORANGE)  # the colour in use: changes nothing
check(inspector.SeparateSpecularColor == 0, "setting the colour in use leaves the switch off")

# Setting Specular Color to a new value turns the switch on.
inspector.SpecularColor = [0.2, 0.4, 1.0]
check(inspector.SeparateSpecularColor == 1, "setting Specular Color turns Separate Specular Color on")

# The old behaviour, a white specular colour that wins over the light's, fails
# the comparison.
inspector.SpecularColor = [1.0, 1.0, 1.0]
equal, difference = phong_equals_surface("white-specular")
check(not equal, "a white specular colour (the old default) passes the comparison with Surface")
check(difference > 50, "a white specular colour is far from Surface at the highlight (%.0f/255)"
      % (difference))
white = render("white-specular.phong", "Phong Surface")

# Kept through a Diffuse Color change: back to orange, the same white highlight.
inspector.DiffuseColor = [0.2, 1.0, 0.2]
inspector.DiffuseColor = ORANGE
difference = float(numpy.abs(render("white-again.phong", "Phong Surface") - white).max()) * 255
check(difference == 0.0, "the set Specular Color survives a Diffuse Color change (%.0f/255)" % (difference))

# Reversible: switched off, the highlights follow the light's colour again.
inspector.SeparateSpecularColor = 0
equal, difference = phong_equals_surface("switched-off")
check(equal, "Separate Specular Color off: Phong Surface differs from Surface by %.0f/255" % (difference))
check(numpy.allclose(list(inspector.SpecularColor), ORANGE),
      "switched off, Specular Color follows the light's colour again (%s)" % list(inspector.SpecularColor))

# A new state keeps the switch as saved (off here, after a colour was set).
inspector.SpecularColor = [0.2, 0.4, 1.0]
inspector.SeparateSpecularColor = 0
new_state = os.path.join(out_dir, "ParaView_LightSpecularColor.new.pvsm")
SaveState(new_state)
check(inspector.SeparateSpecularColor == 0, "the switch can be off with a set colour")

del view
ResetSession()


def loaded_light(path):
    LoadState(path)
    views = GetRenderViews()
    if not check(len(views) == 1 and len(views[0].AdditionalLights) >= 1, path + ": one view with its light"):
        return None, None
    return views[0], views[0].AdditionalLights[0]


view, light = loaded_light(new_state)
if light is not None:
    check(light.SeparateSpecularColor == 0, "a new state keeps Separate Specular Color off")
    check(numpy.allclose(list(light.SpecularColor), light.DiffuseColor),
          "a new state with the switch off: Specular Color reads the light's colour (%s)" % list(light.SpecularColor))
    check(numpy.allclose(light.GetClientSideObject().GetSpecularColor(), light.DiffuseColor),
          "switch off: the light's specular colour is its diffuse colour")
del view, light
ResetSession()

# A state saved before the switch existed: its Specular Color is kept.
old_state = os.path.join(li_testing.SOURCE_DIR, "Testing", "ParaView", "SpecularColorBeforeSwitch.pvsm")
view, light = loaded_light(old_state)
if light is not None:
    print("old state: SeparateSpecularColor", light.SeparateSpecularColor, "SpecularColor", list(light.SpecularColor),
          "vtkLight", light.GetClientSideObject().GetSpecularColor())
    check(numpy.allclose(list(light.DiffuseColor), ORANGE), "the old state's light is orange")
    check(light.SeparateSpecularColor == 1, "an old state turns Separate Specular Color on")
    check(numpy.allclose(list(light.SpecularColor), [0.2, 0.4, 1.0]), "an old state keeps its Specular Color")
    check(numpy.allclose(light.GetClientSideObject().GetSpecularColor(), [0.2, 0.4, 1.0]),
          "the old state's light has its Specular Color")
    view.ViewSize = li_testing.SCREENSHOT_SIZE
    kept = li_testing.read_png(li_testing.screenshot(view, "ParaView_LightSpecularColor.old-state"))
    light.SeparateSpecularColor = 0
    follows = li_testing.read_png(li_testing.screenshot(view, "ParaView_LightSpecularColor.old-state-off"))
    check(float(numpy.abs(kept - follows).max()) * 255 > 20,
          "the old state's blue Specular Color is what the Phong Surface draws")
del view, light
finish()
