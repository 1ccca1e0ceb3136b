# pvbatch TestPhongSurfaceHDRPasses.py: tone mapping and ambient occlusion
# see the model's colour before the clamp (issue #22, fourth row). The bunny
# (Data/Meshes/bunny00.vtp, Weighted Surface Normals) on a plane, white,
# Diffuse 1, Specular 0.5, Specular Power 30, Ambient 0, one scene distant
# light: the lit colour c reaches 1.5 at the highlights. 256 x 256, for each
# pass (Use Tone Mapping, Reinhard, Exposure 1.6; Use Ambient Occlusion):
#  - Clamp Color Automatic (the default): Phong Surface equals Surface within
#    1/255 per channel, and the frame has pixels where the pass saw c > 1
#    (so that a clamp before the pass would show);
#  - Clamp Color On: the colour is clamped before the pass, which differs
#    from Surface at the highlights by what clamping the model first
#    predicts. Both passes act per pixel, monotonically in c: tone mapping
#    T(c), ambient occlusion c ao (ao in [0, 1] from the geometry alone), so
#    the pass of min(c, 1) is min(P(c), P(1)) per channel. P(c) is Surface's
#    frame and P(1) Surface's frame of the colour 1 (Ambient 1, Diffuse 0,
#    Specular 0: VTK draws the ambient colour, white): the Clamp On frame
#    must be min(Surface, Surface of 1) within 1/255.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_testing  # noqa: E402
import li_views  # noqa: E402
from li_testing import check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())

MAX_DIFFERENCE = 1.0  # in 1/255
BUNNY = os.path.join(li_testing.SOURCE_DIR, "Data", "Meshes", "bunny00.vtp")

bunny = WeightedSurfaceNormals(Input=XMLPolyDataReader(FileName=[BUNNY]))
bunny.Splitting = 0
floor_y = -0.4935  # the bunny's lowest y
plane = Plane(Origin=[-1.5, floor_y, -1.5], Point1=[-1.5, floor_y, 1.5], Point2=[1.5, floor_y, -1.5])

view = li_views.make_view()
displays = [Show(bunny, view), Show(plane, view)]
for display in displays:
    display.ColorArrayName = ["POINTS", ""]
li_views.set_camera(view, [1.6, 0.9, 1.9], focal=[0.0, -0.1, 0.0], angle=35.0)
li_views.scene_light(AddLight(view=view), "distant", [1.0, 2.0, 1.5])


def material(ambient, diffuse, specular):
    for display in displays:
        display.Ambient = ambient
        display.Diffuse = diffuse
        display.Specular = specular
        display.SpecularPower = 30.0


def render(stem, representation, clamp=None):
    for display in displays:
        display.Representation = representation
        if clamp is not None:
            display.ClampColor = clamp
    return li_views.shot(view, "PhongSurfaceHDRPasses_%s" % stem)


def set_pass(name, on):
    if name == "tone mapping":
        view.UseToneMapping = int(on)
        view.ToneMappingType = 1  # Reinhard
        view.Exposure = 1.6
    else:
        view.UseAmbientOcclusion = int(on)


for name in ("tone mapping", "SSAO"):
    stem = name.replace(" ", "_")
    set_pass(name, True)
    material(1.0, 0.0, 0.0)
    unit = render(stem + ".unit.surface", "Surface")
    material(0.0, 1.0, 0.5)
    surface = render(stem + ".surface", "Surface")
    automatic = render(stem + ".automatic.phong", "Phong Surface", "Automatic")
    clamped = render(stem + ".clamp_on.phong", "Phong Surface", "On")
    for display in displays:
        display.ClampColor = "Automatic"

    lit = surface.max(axis=2) > 0.02
    over = li_views.differing(surface, numpy.minimum(surface, unit), 0.5)  # the pass saw c > 1
    d = li_views.difference(automatic, surface)
    print("%s: Clamp Color Automatic: Phong Surface vs Surface max %.0f/255 (%d lit pixels, %d where c > 1)"
          % (name, d, numpy.count_nonzero(lit), numpy.count_nonzero(over)))
    check(numpy.count_nonzero(lit) > 0.3 * lit.size, "%s: the scene is lit" % name)
    check(numpy.count_nonzero(over) > 50, "%s: the pass sees c > 1 on %d pixels (a clamp first would show)"
          % (name, numpy.count_nonzero(over)))
    check(d <= MAX_DIFFERENCE + 1e-6, "%s: with Clamp Color Automatic Phong Surface differs from Surface by "
          "%.0f/255 on %d pixels" % (name, d, numpy.count_nonzero(li_views.differing(automatic, surface))))

    predicted = numpy.minimum(surface, unit)
    changed = li_views.differing(clamped, surface)
    off = li_views.difference(clamped, predicted)
    print("%s: Clamp Color On differs from Surface on %d pixels, by up to %.0f/255 (%d of them where c > 1); "
          "against the clamped model's prediction min(Surface, Surface of 1): max %.0f/255"
          % (name, numpy.count_nonzero(changed), li_views.difference(clamped, surface),
             numpy.count_nonzero(changed & over), off))
    check(numpy.count_nonzero(changed) > 0 and not numpy.any(changed & ~over),
          "%s: Clamp Color On changes the frame only where c > 1 (%d pixels, %d elsewhere)"
          % (name, numpy.count_nonzero(changed), numpy.count_nonzero(changed & ~over)))
    check(off <= MAX_DIFFERENCE + 1e-6, "%s: Clamp Color On is %.0f/255 off the clamped model's prediction"
          % (name, off))
    set_pass(name, False)

del view
finish()
