"""Helpers of the view-feature tests (TestPhongSurfaceBlocks.py,
TestPhongSurfaceViewFeatures.py, TestPhongSurfaceClientServer.py): a render
view set up as a VTK-exact scene (ParaView's Surface and the Phong Surface
must then agree within 1/255, see the README's Phong Surface section),
scene lights, screenshots at the view's own size, the exact sphere seen
through each pixel, and differences in 1/255.

A VTK-exact scene: the view's Light Kit off, lights in scene coordinates,
Ambient 0, Specular Power <= 128, the plugin's own fields untouched. VTK's
lighting is then the lecture's model: one colour per light for diffuse and
specular, attenuation, cone and spot exponent as the model has them."""
import os

import numpy

import li_environment
import li_testing

SIZE = 256  # the view: 256 x 256


def make_view(size=SIZE, background=(0.0, 0.0, 0.0)):
    """A render view of size x size pixels with the Light Kit off, no
    orientation axes, a plain background, and FXAA off (pvbatch's default is
    on: its blend depends on the local contrast, so it is not additive, and
    a comparison with the model must not see it; the FXAA test turns it on)."""
    from paraview import simple

    view = simple.CreateRenderView()
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = list(background)
    view.UseLight = 0
    view.UseFXAA = 0
    view.EnableRenderOnInteraction = 0
    return view


def set_camera(view, position, focal=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0), angle=30.0):
    """The camera, set after a first Render (the first view of a pvbatch
    process resets its camera differently from later ones)."""
    from paraview import simple

    simple.Render(view)
    view.CameraPosition = list(position)
    view.CameraFocalPoint = list(focal)
    view.CameraViewUp = list(up)
    view.CameraViewAngle = angle


def scene_light(light, kind, position, focal=(0.0, 0.0, 0.0), intensity=1.0, color=(1.0, 1.0, 1.0),
                cone=30.0, exponent=1.0, attenuation=(1.0, 0.0, 0.0)):
    """Sets a Light proxy (AddLight's) to a scene-coordinate light: kind is
    'distant' (from position towards focal), 'point' or 'spot' (positional;
    a point light is a spot of cone 90, VTK's rule)."""
    light.Coords = "Scene"
    light.Type = "Directional" if kind == "distant" else "Positional"
    light.Position = list(position)
    light.FocalPoint = list(focal)
    light.Intensity = intensity
    light.DiffuseColor = list(color)
    light.ConeAngle = 90.0 if kind == "point" else cone
    light.SpotExponent = exponent
    light.Attenuation = list(attenuation)
    return light


def shot(view, stem, resolution=None):
    """Renders view, saves it as OUTPUT_DIR/<stem>.png at resolution
    (default: the view's size) and returns it as a (rows, columns, 3) float
    array in [0, 1], row 0 at the bottom."""
    from paraview import simple

    os.makedirs(li_testing.OUTPUT_DIR, exist_ok=True)
    path = os.path.join(li_testing.OUTPUT_DIR, stem + ".png")
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(resolution or view.ViewSize))
    return li_testing.read_png(path)


def difference(a, b, mask=None):
    """The largest per-channel difference of two images in 1/255 (over mask)."""
    d = numpy.abs(a - b).max(axis=2)
    if mask is not None:
        d = d[mask]
    return float(d.max()) * 255.0 if d.size else 0.0


def differing(a, b, threshold=1.0):
    """The mask of pixels where a and b differ by more than threshold/255 in a channel."""
    return numpy.abs(a - b).max(axis=2) > (threshold + 0.5) / 255.0


def perspective_rays(view, width, height):
    """(eyes, directions) of the pixel rays of the view's perspective camera."""
    eye = numpy.array(view.CameraPosition, dtype=numpy.float64)
    rays = li_environment.view_rays(view, width, height)
    return numpy.broadcast_to(eye, rays.shape), rays


def parallel_rays(view, width, height):
    """(origins, directions) of the pixel rays of the view's parallel
    projection: parallel to the view direction, through the pixel centres of
    a window 2 CameraParallelScale high centred on the focal point's line of sight."""
    position, forward, right, up = li_environment.camera_frame(view)
    scale = view.CameraParallelScale
    x = (2.0 * (numpy.arange(width) + 0.5) / width - 1.0) * scale * width / height
    y = (2.0 * (numpy.arange(height) + 0.5) / height - 1.0) * scale
    origins = (position[None, None, :] + x[None, :, None] * right[None, None, :]
               + y[:, None, None] * up[None, None, :])
    return origins, numpy.broadcast_to(forward, origins.shape)


def sphere_hits(origins, directions, center, radius):
    """(near, far, miss): the ray parameters of a ray's two intersections with
    the sphere, and the ray's distance of closest approach to the centre in
    radii (< 1: a hit)."""
    oc = origins - numpy.asarray(center, dtype=numpy.float64)[None, None, :]
    b = numpy.sum(oc * directions, axis=2)
    c = numpy.sum(oc * oc, axis=2) - radius * radius
    disc = b * b - c
    root = numpy.sqrt(numpy.maximum(disc, 0.0))
    closest = numpy.sqrt(numpy.maximum(numpy.sum(oc * oc, axis=2) - b * b, 0.0)) / radius
    return -b - root, -b + root, closest


def phong_colour(normals, eye_dirs, light, kd, ks, shininess):
    """The model (no ambient) per pixel for one distant light in scene
    coordinates: kd Ld max(0, n.l) + ks Ls max(0, r.v)^alpha, r = 2(n.l)n - l,
    the light's colour Ld = Ls (intensity x colour) on both terms, as VTK has
    them; v (eye_dirs) points from the surface to the eye. Unclamped."""
    to_light = numpy.subtract(light["position"], light["focal"]).astype(numpy.float64)
    to_light /= numpy.linalg.norm(to_light)
    colour = numpy.asarray(light["color"], dtype=numpy.float64) * light["intensity"]
    ndotl = numpy.einsum("ijk,k->ij", normals, to_light)
    diffuse = numpy.maximum(ndotl, 0.0)
    r = 2.0 * ndotl[..., None] * normals - to_light[None, None, :]
    rdotv = numpy.maximum(numpy.sum(r * eye_dirs, axis=2), 0.0)
    specular = numpy.where(ndotl > 0.0, rdotv ** shininess, 0.0)
    return (diffuse[..., None] * numpy.asarray(kd, dtype=numpy.float64)
            + specular[..., None] * numpy.asarray(ks, dtype=numpy.float64)) * colour


def write_constant_png(stem, value, size=(64, 32)):
    """A constant-colour 8-bit RGB PNG (value: 0..255 per channel) in
    OUTPUT_DIR; returns its path. As an environment it is sRGB-decoded
    (li::SrgbToLinear), see srgb_to_linear."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk

    width, height = size
    pixels = numpy.empty((height * width, 3), dtype=numpy.uint8)
    pixels[:] = numpy.asarray(value, dtype=numpy.uint8)
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    array = numpy_to_vtk(pixels, deep=True)
    array.SetName("PNGImage")
    image.GetPointData().SetScalars(array)
    os.makedirs(li_testing.OUTPUT_DIR, exist_ok=True)
    path = os.path.join(li_testing.OUTPUT_DIR, stem + ".png")
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
    return path


def srgb_to_linear(c):
    """The sRGB transfer function's inverse (IEC 61966-2-1), c in [0, 1]."""
    c = numpy.asarray(c, dtype=numpy.float64)
    return numpy.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def unit_sphere_normals(origins, directions, center, radius, near):
    """(normals, eye directions) at the near hits along the rays."""
    points = origins + near[..., None] * directions
    normals = (points - numpy.asarray(center, dtype=numpy.float64)[None, None, :]) / radius
    return normals, -directions
