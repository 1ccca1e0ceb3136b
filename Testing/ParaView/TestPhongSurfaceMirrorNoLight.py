# pvbatch TestPhongSurfaceMirrorNoLight.py: the mirror term needs no light
# (issue #22, third row). A view with its Light Kit off and no light added
# (VTK's light complexity 0: VTK gives a shader no normals), a unit sphere
# shown as a Phong Surface (Ambient 0, Diffuse 1, Specular 0: nothing but the
# mirror term can light it), 256 x 256, against the model min(1, kr E(r_v)):
#  - a constant white skybox (a white PNG: E = 1), Reflectivity 1: every
#    pixel of the sphere is 255; Reflectivity 0.5: 127.5 (within 1/255), so
#    the sphere is drawn over the white background; per fragment and per
#    vertex;
#  - Data/Environments/city.exr (UseEnvironment): per pixel against the
#    exact sphere's reflection (li_environment.mirror_sphere): mean, max
#    and per-channel bias (bounds below).
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_environment  # noqa: E402
import li_testing  # noqa: E402
import li_views  # noqa: E402
from li_testing import check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
import localillumination  # noqa: E402  (the plugin's Python module)

SIZE = li_views.SIZE
CITY = os.path.join(li_testing.SOURCE_DIR, "Data", "Environments", "city.exr")

view = li_views.make_view()
sphere = Sphere(Radius=1.0, ThetaResolution=512, PhiResolution=512)
display = Show(sphere, view)
display.Representation = "Phong Surface"
display.ColorArrayName = ["POINTS", ""]
display.Ambient = 0.0
display.Diffuse = 1.0
display.Specular = 0.0
li_views.set_camera(view, [0.0, 0.0, 4.0])
check(len(view.AdditionalLights) == 0 and view.UseLight == 0, "no light is on")

white = li_views.write_constant_png("PhongSurfaceMirrorNoLight_white", [255, 255, 255])
localillumination.UseEnvironment(white, view)
origins, rays = li_views.perspective_rays(view, SIZE, SIZE)
inside = li_views.sphere_hits(origins, rays, [0.0, 0.0, 0.0], 1.0)[2] < 0.97
check(numpy.count_nonzero(inside) > 0.2 * SIZE * SIZE, "the sphere covers the view")

for interpolation in ("Per Fragment", "Per Vertex"):
    display.PhongInterpolation = interpolation
    for kr in (1.0, 0.5):
        display.Reflectivity = [kr, kr, kr]
        stem = "PhongSurfaceMirrorNoLight_white_kr%g_%s" % (kr, interpolation.replace(" ", ""))
        image = li_views.shot(view, stem)
        pixels = image[inside] * 255
        model = min(1.0, kr * 1.0) * 255  # kr E, E = 1
        error = float(numpy.abs(pixels - model).max())
        print("%s, kr %g, white skybox: sphere %.0f..%.0f/255, the model %.1f/255 (max error %.1f/255)"
              % (interpolation, kr, pixels.min(), pixels.max(), model, error))
        check(error <= 1.0, "%s, kr %g, no light: the mirror sphere is %.0f..%.0f/255, the model %.1f/255 (%s.png)"
              % (interpolation, kr, pixels.min(), pixels.max(), model, stem))
display.PhongInterpolation = "Per Fragment"

# A real environment, per pixel against the model.
reader = OpenDataFile(CITY)
texels = li_environment.image_array(servermanager.Fetch(reader))
Delete(reader)
KR = 0.5
# Bounds, FXAA off (li_views.make_view), measured: mean 0.34/255 and 99th
# percentile 0.53/255 (the 8-bit rounding), max 2.08/255 on the EXR's
# sharpest texel steps (the GPU's float direction, from the mesh's
# interpolated normals, moves the bilinear weights a little), bias 0.001/255.
MAX_MEAN = 0.5 / 255.0
MAX_ERROR = 3.0 / 255.0
MAX_BIAS = 0.2 / 255.0
display.Reflectivity = [KR, KR, KR]
localillumination.UseEnvironment(CITY, view)
colour, compared = li_environment.mirror_sphere(view, SIZE, texels, KR)
image = li_views.shot(view, "PhongSurfaceMirrorNoLight_city")
signed = (image - colour)[compared]
error = numpy.abs(signed).max(axis=1)
bias = numpy.abs(signed.mean(axis=0)).max()
print("city.exr, kr %g, no light: %d pixels against the model: mean %.3f/255, max %.2f/255, bias %.3f/255 "
      "(bounds: mean %.1f, max %.1f, bias %.1f)" % (KR, error.size, error.mean() * 255, error.max() * 255, bias * 255,
                                                   MAX_MEAN * 255, MAX_ERROR * 255, MAX_BIAS * 255))
check(error.mean() <= MAX_MEAN, "city.exr, no light: mean error %.2f/255" % (error.mean() * 255))
check(error.max() <= MAX_ERROR, "city.exr, no light: max error %.2f/255" % (error.max() * 255))
check(bias <= MAX_BIAS, "city.exr, no light: a channel's bias %.2f/255" % (bias * 255))

del view
finish()
