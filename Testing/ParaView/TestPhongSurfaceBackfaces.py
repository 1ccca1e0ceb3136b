# pvbatch TestPhongSurfaceBackfaces.py: the back faces of a Phong Surface
# are lit by the model (issue #22, second row). A unit sphere clipped at
# z = 0 (a bowl open towards +z, seen from above its rim: the inside, back
# faces, and a strip of the outside, front faces), 256 x 256:
#  - Backface Representation 'Surface' with Backface Ambient Color (0, 1, 0),
#    Ambient 1, Diffuse 0, Specular 0, Use Global Ambient with G = (0, 0.4, 0),
#    front Ambient Color (0.5, 0.5, 0.5): every back-face pixel is the
#    model's ka Oa G = (0, 102, 0), every front-face pixel (0, 51, 0);
#    ParaView's Surface (stock back-face mapper, VTK's model: the ambient
#    colour itself) draws the inside (0, 255, 0).
#  - Back faces lit, VTK-exact (a scene distant light, Ambient 0): with
#    Backface Representation 'Follow Frontface' and with 'Surface' and a
#    Backface Diffuse Color, Phong Surface equals Surface within 1/255.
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

sphere = Sphere(Radius=1.0, ThetaResolution=128, PhiResolution=128)
bowl = Clip(Input=sphere)
bowl.ClipType = "Plane"
bowl.ClipType.Origin = [0.0, 0.0, 0.0]
bowl.ClipType.Normal = [0.0, 0.0, 1.0]
bowl.Invert = 1  # keeps z < 0
bowl.UpdatePipeline()
bounds = bowl.GetDataInformation().GetBounds()
check(bounds[5] <= 1e-6 and bounds[4] < -0.99, "the clip keeps the lower half (z bounds %s)" % (bounds[4:6],))

view = li_views.make_view()
display = Show(bowl, view)
display.ColorArrayName = ["POINTS", ""]
li_views.set_camera(view, [0.0, -3.0, 1.5], angle=40.0)

# Which face each pixel's ray sees first: the near hit on the kept half
# (z < 0) is the outside (front faces); a near hit on the clipped half whose
# far hit is kept is the inside (back faces). Pixels within 0.03 of the rim
# plane, or within 3% of the silhouette, are the tessellation's and left out.
origins, rays = li_views.perspective_rays(view, li_views.SIZE, li_views.SIZE)
near, far, closest = li_views.sphere_hits(origins, rays, [0.0, 0.0, 0.0], 1.0)
z_near = origins[..., 2] + near * rays[..., 2]
z_far = origins[..., 2] + far * rays[..., 2]
hit = closest < 0.97
front = hit & (z_near < -0.03)
back = hit & (z_near > 0.03) & (z_far < -0.03)
check(numpy.count_nonzero(back) > 5000 and numpy.count_nonzero(front) > 2000,
      "the view shows the inside (%d pixels) and the outside (%d pixels)"
      % (numpy.count_nonzero(back), numpy.count_nonzero(front)))


def render(stem, representation):
    display.Representation = representation
    return li_views.shot(view, "PhongSurfaceBackfaces_%s.%s" % (stem, representation.replace(" ", "")))


def colour_range(image, mask):
    pixels = numpy.round(image[mask] * 255)
    return pixels.min(axis=0), pixels.max(axis=0)


# --- The ambient term of the back faces: ka Oa G. ---------------------------
li_views.scene_light(AddLight(view=view), "distant", [0.0, 0.0, 1.0], intensity=0.0)  # no direct light
display.BackfaceRepresentation = "Surface"
display.BackfaceAmbientColor = [0.0, 1.0, 0.0]
display.AmbientColor = [0.5, 0.5, 0.5]
display.Ambient = 1.0
display.Diffuse = 0.0
display.Specular = 0.0
display.UseGlobalAmbient = 1
display.GlobalAmbient = [0.0, 0.4, 0.0]
for name, image in (("Phong Surface", render("ambient", "Phong Surface")), ("Surface", render("ambient", "Surface"))):
    (back_low, back_high), (front_low, front_high) = colour_range(image, back), colour_range(image, front)
    print("%s: inside %s..%s, outside %s..%s" % (name, back_low, back_high, front_low, front_high))
    if name == "Phong Surface":
        # ka Oa G: (0, 1, 0) x (0, 0.4, 0) = (0, 102, 0) inside, (0, 51, 0) outside.
        check(numpy.array_equal(back_low, [0, 102, 0]) and numpy.array_equal(back_high, [0, 102, 0]),
              "Phong Surface: the inside is ka Oa G = (0, 102, 0) (got %s..%s)" % (back_low, back_high))
        check(numpy.array_equal(front_low, [0, 51, 0]) and numpy.array_equal(front_high, [0, 51, 0]),
              "Phong Surface: the outside is ka Oa G = (0, 51, 0) (got %s..%s)" % (front_low, front_high))
    else:
        # The scene is what the issue describes: VTK's model draws the ambient colour itself.
        check(numpy.array_equal(back_low, [0, 255, 0]) and numpy.array_equal(back_high, [0, 255, 0]),
              "Surface: the inside is the back ambient colour (0, 255, 0) (got %s..%s)" % (back_low, back_high))
display.UseGlobalAmbient = 0
display.GlobalAmbient = [0.0, 0.0, 0.0]

# --- Lit back faces, VTK-exact: Phong Surface equals Surface. ---------------
light = view.AdditionalLights[0]
li_views.scene_light(light, "distant", [1.0, -1.0, 2.0])
display.Ambient = 0.0
display.Diffuse = 1.0
display.Specular = 0.3
display.SpecularPower = 30.0
display.AmbientColor = [1.0, 1.0, 1.0]
display.DiffuseColor = [1.0, 0.8, 0.6]
for mode, back_colour in (("Follow Frontface", None), ("Surface", [0.2, 0.4, 1.0])):
    display.BackfaceRepresentation = mode
    if back_colour:
        display.BackfaceDiffuseColor = back_colour
    stem = mode.replace(" ", "")
    phong = render(stem, "Phong Surface")
    surface = render(stem, "Surface")
    d = li_views.difference(phong, surface)
    inside_mean = phong[back].mean(axis=0) * 255
    print("%s: Phong Surface vs Surface max %.0f/255; the inside's mean %s/255"
          % (mode, d, numpy.round(inside_mean, 1)))
    check(d <= MAX_DIFFERENCE + 1e-6, "Backface Representation %s: Phong Surface differs from Surface by %.0f/255"
          % (mode, d))
    check(inside_mean.max() > 20, "Backface Representation %s: the inside is lit" % mode)
    if back_colour:
        # The back faces take the back-face colour: blue over red inside.
        check(inside_mean[2] > 2.0 * inside_mean[0], "Backface Representation Surface: the inside is the "
              "Backface Diffuse Color (mean %s/255)" % numpy.round(inside_mean, 1))

del view
finish()
