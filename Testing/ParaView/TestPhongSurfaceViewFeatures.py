# pvbatch TestPhongSurfaceViewFeatures.py: the Phong Surface under the
# render view's other features (issue #22, last rows). A unit sphere (512 x
# 512 facets) lit by one scene distant light, Diffuse 1, Specular 0.6,
# Specular Power 40, Ambient 0, 256 x 256:
#  - Camera Parallel Projection: against an orthographic evaluation of the
#    model (parallel rays; v = (0, 0, 1) in view coordinates, the same at
#    every pixel) on the exact sphere, per pixel within 1/255; ParaView's
#    Surface is measured against the same evaluation and printed (VTK's
#    lighting keeps v = -p/|p|, the perspective eye vector, so its highlight
#    sits elsewhere).
#  - FXAA (Use FXAA), Flat interpolation (on a coarse sphere, 48 x 24
#    facets), and a screenshot at twice the view's size: Phong Surface equals
#    Surface within 1/255 per channel, and each feature changes the frame
#    (so it is exercised).
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_views  # noqa: E402
from li_testing import check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())

MAX_DIFFERENCE = 1.0  # in 1/255
SIZE = li_views.SIZE
KD, KS, SHININESS = 1.0, 0.6, 40.0
LIGHT = dict(kind="distant", position=[1.0, 1.0, 2.0], focal=[0.0, 0.0, 0.0], intensity=1.0, color=[1.0, 1.0, 1.0])

view = li_views.make_view()
sphere = Sphere(Radius=1.0, ThetaResolution=512, PhiResolution=512)
display = Show(sphere, view)
display.ColorArrayName = ["POINTS", ""]
display.Ambient = 0.0
display.Diffuse = KD
display.Specular = KS
display.SpecularPower = SHININESS
li_views.set_camera(view, [0.0, 0.0, 4.0])
li_views.scene_light(AddLight(view=view), **LIGHT)


def render(stem, representation, resolution=None):
    display.Representation = representation
    return li_views.shot(view, "PhongSurfaceViewFeatures_%s.%s" % (stem, representation.replace(" ", "")), resolution)


# --- Parallel projection against the orthographic model ---------------------
view.CameraParallelProjection = 1
view.CameraParallelScale = 1.2
origins, rays = li_views.parallel_rays(view, SIZE, SIZE)
near, _, closest = li_views.sphere_hits(origins, rays, [0.0, 0.0, 0.0], 1.0)
normals, eye = li_views.unit_sphere_normals(origins, rays, [0.0, 0.0, 0.0], 1.0, near)
model = numpy.clip(li_views.phong_colour(normals, eye, LIGHT, [KD] * 3, [KS] * 3, SHININESS), 0.0, 1.0)
compared = closest < 0.95
results = {}
for representation in ("Phong Surface", "Surface"):
    image = render("parallel", representation)
    error = numpy.abs(image - model).max(axis=2)[compared] * 255
    results[representation] = error
    print("parallel projection, %s against the orthographic model: %d pixels, max %.1f/255, mean %.3f/255, "
          "%d pixels over 1/255" % (representation, error.size, error.max(), error.mean(),
                                    numpy.count_nonzero(error > 1.0)))
check(numpy.count_nonzero(compared) > 0.3 * SIZE * SIZE, "parallel projection: the sphere covers the view")
check(model[compared].max() > 0.99, "parallel projection: the model's highlight is in view")
check(results["Phong Surface"].max() <= MAX_DIFFERENCE, "parallel projection: Phong Surface is %.1f/255 off the "
      "orthographic model (Surface: %.1f/255)" % (results["Phong Surface"].max(), results["Surface"].max()))
view.CameraParallelProjection = 0


def equal(stem, resolution=None):
    surface = render(stem, "Surface", resolution)
    phong = render(stem, "Phong Surface", resolution)
    d = li_views.difference(surface, phong)
    print("%s: Phong Surface vs Surface max %.0f/255 (%d x %d)" % (stem, d, surface.shape[1], surface.shape[0]))
    check(d <= MAX_DIFFERENCE + 1e-6, "%s: Phong Surface differs from Surface by %.0f/255 on %d pixels"
          % (stem, d, numpy.count_nonzero(li_views.differing(surface, phong))))
    return surface


plain = equal("plain")

view.UseFXAA = 1
fxaa = equal("fxaa")
view.UseFXAA = 0
check(numpy.count_nonzero(li_views.differing(fxaa, plain, 0.0)) > 50, "FXAA changes the frame (its silhouette)")

# Flat on a coarse sphere (48 x 24 facets), whose facets show.
sphere.ThetaResolution = 48
sphere.PhiResolution = 24
smooth = equal("coarse")
display.Interpolation = "Flat"
flat = equal("flat")
display.Interpolation = "Gouraud"
sphere.ThetaResolution = 512
sphere.PhiResolution = 512
check(li_views.difference(flat, smooth) > 20, "Flat interpolation changes the frame (facets: %.0f/255)"
      % li_views.difference(flat, smooth))

double = equal("screenshot_2x", [2 * SIZE, 2 * SIZE])
check(double.shape[:2] == (2 * SIZE, 2 * SIZE), "the screenshot is twice the view's size (%s)" % (double.shape[:2],))

del view
finish()
