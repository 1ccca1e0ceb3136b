"""The skybox check of the environment tests (pvbatch and the GUI smoke test):
a render view whose Background is 'Skybox' with an equirectangular texture
shows, at each pixel, the texel VTK 9.2's vtkSkybox (Sphere projection) looks
up along that pixel's view ray, gamma-corrected with pow(c, 1/2.2).

The mapping (vtkOpenGLSkybox.cxx, with the floor frame vtkPVRenderView sets:
FloorRight = EnvironmentRight x EnvironmentUp, FloorPlane (0, 1, 0, 0)), for
the defaults up = +Y, right = +X and a unit ray d:
    u = atan2(d.z, d.x) / (2 pi) + 0.5,   v = asin(d.y) / pi + 0.5,
sampled at level 0 with bilinear filtering and repeat wrapping; v = 0 is the
texture's row 0, the image's bottom (vtkOpenImageIOReader's row order). So
+X is the image's centre column, +Y its top row."""
import math

import numpy

import li_testing
from li_testing import check

# Measured on the fixture's Xvfb (Mesa llvmpipe), Data/Environments/city.exr
# at 300x300, over the pixels compared (expected colour in [0.05, 0.95]):
#   looking along +X (60 degrees):   mean 2.36/255, 99th percentile 23/255
#   looking up and back (45 degrees): mean 1.86/255, 99th percentile 13/255
# The large errors sit on the image's sharp edges only and have no
# systematic offset: shifting the reference by 1/8 texel in any direction
# raises the mean (2.72/255 and more), by one texel to 8/255 and more. They
# are the GPU's per-fragment direction and filtering precision (about half a
# texel of the 1024-wide image, 0.18 degrees, here), so the per-pixel check
# allows SLACK = 0.5 texel of lookup position: every compared pixel within
# MAX_ERROR of the range of lookups within half a texel of its ray (measured:
# max 5.2/255 and 1.8/255; the 8-bit rounding is 0.5/255), and the mean
# error against the exact ray at most MAX_MEAN_ERROR. A flipped image is off
# by 100/255 and more, a one-texel shift fails the mean.
MAX_ERROR = 8.0 / 255.0
MAX_MEAN_ERROR = 3.0 / 255.0
SLACK = 0.5

def image_array(image):
    """vtkImageData (3+ components, row 0 at the bottom) as a (rows, columns, 3) float64 array."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    width, height, _ = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).astype(numpy.float64)
    return values.reshape(height, width, -1)[:, :, :3]


def camera_frame(view):
    """(position, forward, right, up) of view's camera: unit vectors, up made
    orthogonal to the view direction."""
    position = numpy.array(view.CameraPosition, dtype=numpy.float64)
    forward = numpy.array(view.CameraFocalPoint, dtype=numpy.float64) - position
    forward /= numpy.linalg.norm(forward)
    right = numpy.cross(forward, numpy.array(view.CameraViewUp, dtype=numpy.float64))
    right /= numpy.linalg.norm(right)
    return position, forward, right, numpy.cross(right, forward)


def view_rays(view, width, height):
    """Unit world directions through the pixel centres of a width x height
    render of view's camera (rows bottom first, as read_png returns them)."""
    _, forward, right, up = camera_frame(view)
    half = math.tan(math.radians(view.CameraViewAngle) / 2.0)
    x = (2.0 * (numpy.arange(width) + 0.5) / width - 1.0) * half * width / height
    y = (2.0 * (numpy.arange(height) + 0.5) / height - 1.0) * half
    rays = forward[None, None, :] + x[None, :, None] * right[None, None, :] + y[:, None, None] * up[None, None, :]
    return rays / numpy.linalg.norm(rays, axis=2)[:, :, None]


def skybox_colors(texels, rays, ds=0.0, dt=0.0):
    """What the skybox draws along rays: bilinear, repeat-wrapped lookup of
    the equirectangular texels, then pow(c, 1/2.2), clamped to [0, 1]. Also
    the lowest and highest of the four texels each lookup blends, gamma
    corrected the same way (per channel). ds, dt: an offset of the lookup
    in texels (along u and v)."""
    rows, columns, _ = texels.shape
    u = numpy.arctan2(rays[..., 2], rays[..., 0]) / (2.0 * math.pi) + 0.5
    v = numpy.arcsin(numpy.clip(rays[..., 1], -1.0, 1.0)) / math.pi + 0.5
    s = u * columns - 0.5 + ds
    t = v * rows - 0.5 + dt
    s0 = numpy.floor(s)
    t0 = numpy.floor(t)
    fs = (s - s0)[..., None]
    ft = (t - t0)[..., None]
    s0 = s0.astype(int) % columns
    t0 = t0.astype(int) % rows
    s1 = (s0 + 1) % columns
    t1 = (t0 + 1) % rows
    corners = [texels[t0, s0], texels[t0, s1], texels[t1, s0], texels[t1, s1]]
    linear = (1 - ft) * ((1 - fs) * corners[0] + fs * corners[1]) + ft * ((1 - fs) * corners[2] + fs * corners[3])

    def gamma(c):
        return numpy.clip(numpy.power(numpy.maximum(c, 0.0), 1.0 / 2.2), 0.0, 1.0)

    return gamma(linear), gamma(numpy.minimum.reduce(corners)), gamma(numpy.maximum.reduce(corners))


def check_skybox(view, texels, stem, background, max_exact=None):
    """Renders view (a Skybox background over texels, nothing else visible)
    and checks it: no pixel is the plain background colour; over the pixels
    whose expected colour (skybox_colors along the pixel's ray) lies in
    [0.05, 0.95] in every channel (clear of the clamp at 1 and of pow's
    steep start), the mean error is at most MAX_MEAN_ERROR, and every pixel
    lies within MAX_ERROR of the range of lookups at most SLACK texels away
    from its ray's (see SLACK); with max_exact, also every pixel within
    max_exact of the lookup along its ray. Returns the screenshot's path."""
    path = li_testing.screenshot(view, stem)
    actual = li_testing.read_png(path)
    height, width, _ = actual.shape
    rays = view_rays(view, width, height)
    expected = skybox_colors(texels, rays)[0]
    plain = numpy.all(numpy.abs(actual - numpy.array(background)[None, None, :]) < 1.5 / 255.0, axis=2)
    check(numpy.count_nonzero(plain) < 0.01 * width * height,
          "%s: %d of %d pixels are the background colour: the skybox is not drawn"
          % (stem, numpy.count_nonzero(plain), width * height))
    compared = numpy.all((expected >= 0.05) & (expected <= 0.95), axis=2)
    count = int(numpy.count_nonzero(compared))
    if not check(count > 0.2 * width * height, "%s: only %d pixels to compare" % (stem, count)):
        return path
    error = numpy.abs(actual - expected).max(axis=2)[compared]
    lookups = [skybox_colors(texels, rays, ds, dt)[0] for ds in (-SLACK, 0.0, SLACK) for dt in (-SLACK, 0.0, SLACK)]
    lowest = numpy.minimum.reduce(lookups)
    highest = numpy.maximum.reduce(lookups)
    outside = numpy.maximum(numpy.maximum(lowest - actual, actual - highest), 0.0).max(axis=2)[compared]
    print("%s: camera %s -> %s, up %s, angle %g; %d pixels against the skybox lookup along their rays: "
          "mean %.3f/255, 99th percentile %.3f/255, max %.3f/255; outside the lookups within %g texel: max %.3f/255"
          % (stem, list(view.CameraPosition), list(view.CameraFocalPoint), list(view.CameraViewUp),
             view.CameraViewAngle, count, error.mean() * 255, numpy.percentile(error, 99) * 255, error.max() * 255,
             SLACK, outside.max() * 255))
    check(error.mean() <= MAX_MEAN_ERROR, "%s: mean error %.2f/255 > %.2f/255 (%s)"
          % (stem, error.mean() * 255, MAX_MEAN_ERROR * 255, path))
    if max_exact is not None:
        check(error.max() <= max_exact, "%s: max error %.2f/255 > %.2f/255 (%s)"
              % (stem, error.max() * 255, max_exact * 255, path))
    check(outside.max() <= MAX_ERROR, "%s: a pixel %.2f/255 outside the lookups within %g texel (max %.2f/255; %s)"
          % (stem, outside.max() * 255, SLACK, MAX_ERROR * 255, path))
    return path


def look(view, direction, up=(0.0, 1.0, 0.0), angle=60.0):
    """A camera at the origin looking along direction (the skybox ignores the position)."""
    view.CameraPosition = [0.0, 0.0, 0.0]
    view.CameraFocalPoint = list(direction)
    view.CameraViewUp = list(up)
    view.CameraViewAngle = angle


# The mirror sphere (mirror_sphere) against the Phong Surface of
# TestPhongSurfaceEnvironment.py (city.exr, kr 0.5, 300 x 300).
# Measured on the fixture's Xvfb (Mesa llvmpipe) over the compared pixels
# (rays within 0.95 of the sphere's radius from its centre): mean |error|
# 1.45/255 and a largest channel bias (mean signed error) of 0.14/255, in the
# default and the turned frame alike, the same at 512, 1024 and 1536 facets
# around and with the lookup shifted by half a pixel worse (3.8/255 and up).
# The residual sits on the EXR's sharp edges only (99th percentile 21/255).
# That test runs with pvbatch's default Use FXAA on, and the residual is
# FXAA's blend across those edges: with FXAA off the same renders give mean
# 0.34/255 and 99th percentile 0.53/255 (measured for issue #22;
# TestPhongSurfaceMirrorNoLight.py holds its renders, FXAA off, to that).
# So the checks are a mean of 2/255 and a bias of 0.5/255 per channel; a 5%
# tint gives a bias of 3.0/255 and the environment not turned a mean of
# 57/255: both fail (checked there).
MIRROR_MAX_MEAN_ERROR = 2.0 / 255.0
MIRROR_MAX_BIAS = 0.5 / 255.0


def mirror_sphere(view, size, texels, kr, up=(0.0, 1.0, 0.0), right=(1.0, 0.0, 0.0)):
    """(colours, mask): min(1, kr E(r_v)) of the exact unit sphere at the
    origin per pixel of a size x size render of view, E the bilinear lookup of
    texels (linear, longitude wrapped, latitude clamped) in the frame of up
    and right, r_v the view reflection along the pixel's ray; and the pixels
    whose ray passes the centre closer than 0.95."""
    rays = view_rays(view, size, size)
    eye = numpy.array(view.CameraPosition, dtype=numpy.float64)
    b = numpy.einsum("ijk,k->ij", rays, eye)
    c = eye.dot(eye) - 1.0
    disc = b * b - c
    inside = disc > (1.0 - 0.95**2)  # the ray passes the centre closer than 0.95
    t = -b - numpy.sqrt(numpy.maximum(disc, 0.0))
    n = eye[None, None, :] + t[..., None] * rays
    v = -rays
    r = 2.0 * numpy.sum(n * v, axis=2)[..., None] * n - v
    up = numpy.array(up, dtype=numpy.float64)
    up /= numpy.linalg.norm(up)
    right = numpy.array(right, dtype=numpy.float64)
    right -= right.dot(up) * up
    right /= numpy.linalg.norm(right)
    front = numpy.cross(right, up)
    e = numpy.stack([r.dot(front), r.dot(up), r.dot(right)], axis=2)
    e /= numpy.linalg.norm(e, axis=2)[..., None]
    rows, columns, _ = texels.shape
    u = 0.5 * numpy.arctan2(e[..., 0], e[..., 2]) / math.pi + 0.5
    w = numpy.arctan2(e[..., 1], numpy.hypot(e[..., 0], e[..., 2])) / math.pi + 0.5
    x = u * columns - 0.5
    y = numpy.clip(w * rows - 0.5, 0.0, rows - 1.0)
    i0 = numpy.floor(x)
    j0 = numpy.floor(y)
    fx = (x - i0)[..., None]
    fy = (y - j0)[..., None]
    i0 = i0.astype(int) % columns
    i1 = (i0 + 1) % columns
    j0 = j0.astype(int)
    j1 = numpy.minimum(j0 + 1, rows - 1)
    bottom = texels[j0, i0] + (texels[j0, i1] - texels[j0, i0]) * fx
    top = texels[j1, i0] + (texels[j1, i1] - texels[j1, i0]) * fx
    colour = numpy.clip(kr * (bottom + (top - bottom) * fy), 0.0, 1.0)
    return colour, inside
