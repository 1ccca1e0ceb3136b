# pvbatch TestPhongSurfaceEnvironment.py: the Phong Surface reflects the
# view's environment (issue #14's ParaView route, end to end).
#  - A view whose environment is Data/Environments/city.exr
#    (localillumination.UseEnvironment: Background 'Skybox', the plugin's
#    OpenImageIOTexture) and a sphere shown as a Phong Surface with Ambient,
#    Diffuse and Specular 0 and Reflectivity kr: every pixel is
#    min(1, kr E(r_v)), r_v the view reflection of the exact sphere along the
#    pixel's ray, E the bilinear lookup of the EXR's linear texels (longitude
#    wrapped, latitude clamped) in the frame of Environment North/East.
#  - The environment turned (the renderer's EnvironmentRight to +Z, what
#    ParaView's "Skybox Rotate" camera manipulator changes; the view's
#    Environment North/East properties orient only OSPRay's path tracer in
#    ParaView 5.11): the reflection turns with it (against its own
#    expectation), and no longer matches the default one.
#  - Reflectivity 0: the sphere is black.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_environment  # noqa: E402
import li_testing  # noqa: E402
from li_testing import check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
import localillumination  # noqa: E402  (the plugin's Python module)

os.makedirs(li_testing.OUTPUT_DIR, exist_ok=True)
CITY = os.path.join(li_testing.SOURCE_DIR, "Data", "Environments", "city.exr")
KR = 0.5
SIZE = li_testing.SCREENSHOT_SIZE[0]  # square: the view and its screenshot
MAX_MEAN_ERROR = li_environment.MIRROR_MAX_MEAN_ERROR  # the measurements: li_environment.py
MAX_BIAS = li_environment.MIRROR_MAX_BIAS

reader = OpenDataFile(CITY)
texels = li_environment.image_array(servermanager.Fetch(reader))
Delete(reader)

view = CreateRenderView()
view.ViewSize = [SIZE, SIZE]
view.OrientationAxesVisibility = 0
localillumination.UseEnvironment(CITY, view)
sphere = Sphere(Radius=1.0, ThetaResolution=512, PhiResolution=512)
display = Show(sphere, view)
display.Representation = "Phong Surface"
display.ColorArrayName = ["POINTS", ""]
display.Ambient = 0.0
display.Diffuse = 0.0
display.Specular = 0.0
display.Reflectivity = [KR, KR, KR]
Render(view)
view.CameraPosition = [0.0, 0.0, 4.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0


def expected(up, right):
    """(colours, mask) of the mirror sphere in the frame (up, right)."""
    return li_environment.mirror_sphere(view, SIZE, texels, KR, up, right)


def errors(stem, reference):
    """(mean |error|, largest |mean signed error| of a channel, 99th percentile
    of |error|, pixels compared, screenshot) of a render against reference."""
    path = li_testing.screenshot(view, stem)
    actual = li_testing.read_png(path)
    colour, inside = reference
    signed = (actual - colour)[inside]
    error = numpy.abs(signed).max(axis=1)
    bias = numpy.abs(signed.mean(axis=0)).max()
    return error.mean(), bias, numpy.percentile(error, 99), int(numpy.count_nonzero(inside)), path


def check_render(stem, reference, what):
    mean, bias, p99, count, path = errors(stem, reference)
    print("%s: %d pixels, mean %.3f/255, bias %.3f/255, 99th percentile %.2f/255"
          % (what, count, mean * 255, bias * 255, p99 * 255))
    check(count > 0.3 * SIZE * SIZE, "%s: the sphere covers the view (%d pixels)" % (what, count))
    check(mean <= MAX_MEAN_ERROR, "%s: mean error %.2f/255 > %.2f/255 (%s)"
          % (what, mean * 255, MAX_MEAN_ERROR * 255, path))
    check(bias <= MAX_BIAS, "%s: a channel's mean signed error %.2f/255 > %.2f/255 (%s)"
          % (what, bias * 255, MAX_BIAS * 255, path))
    return mean, bias


def fails(stem, reference, what):
    """A wrong expectation must fail the checks of check_render."""
    mean, bias, _, _, _ = errors(stem, reference)
    print("%s (must fail): mean %.3f/255, bias %.3f/255" % (what, mean * 255, bias * 255))
    check(mean > MAX_MEAN_ERROR or bias > MAX_BIAS, "%s fails the comparison" % what)


default_frame = expected((0.0, 1.0, 0.0), (1.0, 0.0, 0.0))
check_render("PhongSurfaceEnvironment_default", default_frame, "the view's environment reflected")
fails("PhongSurfaceEnvironment_default", (numpy.clip(default_frame[0] * 1.05, 0.0, 1.0), default_frame[1]),
      "a 5% tint")

renderer = view.GetRenderer()
renderer.SetEnvironmentRight(0.0, 0.0, 1.0)
turned_frame = expected((0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
check_render("PhongSurfaceEnvironment_right_z", turned_frame, "EnvironmentRight +Z")
fails("PhongSurfaceEnvironment_right_z", default_frame, "the environment not turned")
renderer.SetEnvironmentRight(1.0, 0.0, 0.0)

display.Reflectivity = [0.0, 0.0, 0.0]
path = li_testing.screenshot(view, "PhongSurfaceEnvironment_kr0")
black = li_testing.read_png(path).max(axis=2)[default_frame[1]]
check(black.max() <= 0.5 / 255.0, "Reflectivity 0: the sphere is black (max %.2f/255)" % (black.max() * 255))

del view
finish()
