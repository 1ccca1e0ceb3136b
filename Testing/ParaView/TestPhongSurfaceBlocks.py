# pvbatch TestPhongSurfaceBlocks.py: Block Colors, Block Opacities and block
# visibility in the Phong Surface, as ParaView's Surface applies them (issue
# #22, first row). A multiblock of two spheres (GroupDatasets, blocks named
# after the sources: /Root/Sphere1 and /Root/Sphere2), 256 x 256, VTK-exact
# scenes (Light Kit off, one scene light, Ambient 0, Specular Power 40):
#  - Block Colors ['/Root/Sphere2', 1, 0, 0] and Block Opacities
#    ['/Root/Sphere2', 0.3], under a distant, a point and a spot light (the
#    latter two with attenuation, the spot with its cone edge across the
#    spheres and an exponent): Phong Surface equals Surface within 1/255 per
#    channel, every pixel; and the red, 30%-opaque sphere is what the Phong
#    Surface draws (red over green and blue, no pixel brighter than 0.3).
#  - Block visibility (BlockSelectors ['/Root/Sphere1']): Sphere2 is not
#    drawn, Phong Surface equals Surface.
#  - The mirror term (Reflectivity kr, a constant environment E0 as the
#    view's skybox, a constant-colour PNG): Phong = Surface + alpha kr E0 per
#    pixel, alpha the block's opacity, clamped where the opaque block
#    saturates; checked within MAX_MIRROR (below), with kr chosen so that the
#    opaque sphere clamps at its highlight.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_testing  # noqa: E402
import li_views  # noqa: E402
from li_testing import check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
import localillumination  # noqa: E402  (the plugin's Python module)

MAX_DIFFERENCE = 1.0  # Phong Surface vs Surface, in 1/255 (VTK-exact scenes)
OPACITY = 0.3
CENTERS = ([-0.55, 0.0, 0.0], [0.55, 0.0, 0.0])
RADIUS = 0.5

sphere1 = Sphere(registrationName="Sphere1", Center=CENTERS[0], Radius=RADIUS,
                 ThetaResolution=128, PhiResolution=64)
sphere2 = Sphere(registrationName="Sphere2", Center=CENTERS[1], Radius=RADIUS,
                 ThetaResolution=128, PhiResolution=64)
group = GroupDatasets(Input=[sphere1, sphere2])
group.UpdatePipeline()

view = li_views.make_view()
display = Show(group, view)
display.ColorArrayName = ["POINTS", ""]
display.Ambient = 0.0
display.Diffuse = 1.0
display.Specular = 0.4
display.SpecularPower = 40.0
display.BlockColors = ["/Root/Sphere2", "1", "0", "0"]
display.BlockOpacities = ["/Root/Sphere2", str(OPACITY)]
li_views.set_camera(view, [0.0, 0.0, 4.0])
light = AddLight(view=view)

# The spheres' pixels (the ray passes the centre within 0.97 radii) and the
# pixels clear of both silhouettes (beyond 1.03 radii): the rim between is
# the tessellation's.
origins, rays = li_views.perspective_rays(view, li_views.SIZE, li_views.SIZE)
hits = [li_views.sphere_hits(origins, rays, c, RADIUS) for c in CENTERS]
inside = [h[2] < 0.97 for h in hits]
outside = (hits[0][2] > 1.03) & (hits[1][2] > 1.03)


def render_both(stem):
    display.Representation = "Surface"
    surface = li_views.shot(view, "PhongSurfaceBlocks_%s.surface" % stem)
    display.Representation = "Phong Surface"
    phong = li_views.shot(view, "PhongSurfaceBlocks_%s.phong" % stem)
    return surface, phong


def check_equal(stem, surface, phong):
    d = li_views.difference(surface, phong)
    count = int(numpy.count_nonzero(li_views.differing(surface, phong)))
    print("%s: Phong Surface vs Surface max %.0f/255 (%d pixels over %.0f/255)" % (stem, d, count, MAX_DIFFERENCE))
    check(d <= MAX_DIFFERENCE + 1e-6, "%s: Phong Surface differs from Surface by %.0f/255 on %d pixels"
          % (stem, d, count))
    return d


def check_block_drawn(stem, image):
    """Sphere2 is red and translucent; Sphere1 white and opaque."""
    red, green, blue = (image[..., i][inside[1]] for i in range(3))
    lit = red > 0.02
    check(numpy.count_nonzero(lit) > 0.5 * numpy.count_nonzero(inside[1]), "%s: Sphere2 is lit" % stem)
    check(red[lit].mean() > 3.0 * max(green[lit].mean(), blue[lit].mean()),
          "%s: Sphere2 is red (mean %.1f, %.1f, %.1f /255)" % (stem, red[lit].mean() * 255, green[lit].mean() * 255,
                                                               blue[lit].mean() * 255))
    # Over the black background the translucent sphere (two layers: its near
    # side and the inside of its far side) shows at most 1 - (1 - 0.3)^2 =
    # 51% of what the opaque one shows, which its far side's layer only
    # approaches where it is lit as brightly.
    opaque = image[..., 0][inside[0]].mean()
    check(red.mean() < 0.6 * opaque, "%s: Sphere2 is translucent (mean red %.1f/255, Sphere1's %.1f/255)"
          % (stem, red.mean() * 255, opaque * 255))
    white = image[inside[0]]
    check(numpy.abs(white[:, 0] - white[:, 2]).max() <= 1.0 / 255.0, "%s: Sphere1 keeps its white" % stem)


# Every light type; the point and spot lights attenuated, the spot's cone
# edge across the spheres.
lights = {
    "distant": dict(kind="distant", position=[1.0, 1.0, 2.0]),
    "point": dict(kind="point", position=[0.3, 1.2, 1.6], attenuation=[1.0, 0.3, 0.1], intensity=1.5),
    "spot": dict(kind="spot", position=[0.0, 1.5, 2.5], cone=22.0, exponent=3.0, attenuation=[1.0, 0.1, 0.05],
                 intensity=1.5),
}
for stem, settings in lights.items():
    li_views.scene_light(light, **settings)
    surface, phong = render_both(stem)
    check_equal(stem, surface, phong)
    check_block_drawn(stem + " (Phong Surface)", phong)

# Block visibility: only Sphere1.
li_views.scene_light(light, **lights["distant"])
display.BlockSelectors = ["/Root/Sphere1"]
surface, phong = render_both("visibility")
check_equal("visibility", surface, phong)
hidden = phong[inside[1]].max() * 255
check(hidden <= 0.5, "visibility: Sphere2 hidden (brightest %.0f/255 where it was)" % hidden)
check(phong[inside[0]].max(axis=1).mean() > 0.1, "visibility: Sphere1 still drawn")
display.BlockSelectors = ["/Root"]

# The mirror term with a constant environment E0 (a grey PNG, sRGB 128).
E0_SRGB = 128
e0 = float(li_views.srgb_to_linear(E0_SRGB / 255.0))
localillumination.UseEnvironment(li_views.write_constant_png("PhongSurfaceBlocks_E0", [E0_SRGB] * 3), view)
# The translucent sphere is two layers (its near side and the inside of its
# far side, both lit and both reflecting E0): alpha = 1 - (1 - 0.3)^2 of the
# term reaches the frame there, 1 over the opaque sphere. Neither layer is
# clamped before depth peeling's blend (Clamp Color Automatic, as VTK's
# colour), the frame clamps at 1.
ALPHA = {0: 1.0, 1: 1.0 - (1.0 - OPACITY) ** 2}
# Bounds: the expectation is Surface's 8-bit pixel plus the exact term, and
# the Phong Surface's pixel is rounded once more: 1/255 (0.5 + 0.5) where one
# layer is drawn. Depth peeling writes the translucent block's front layer
# and its back layer to 8-bit textures before it blends them over the frame:
# 0.5 + 0.7 x 0.5 + 0.5 in each image, 2.7/255 at worst; measured 1.98/255
# (kr 0.25). The bound, 2.5/255, still fails the term added once (alpha 0.3:
# 2.9/255 short) or not at all (7/255 short).
MAX_MIRROR = 1.0
MAX_MIRROR_TRANSLUCENT = 2.5
for kr in (0.25, 1.0):
    display.Reflectivity = [0.0, 0.0, 0.0]
    surface, _ = render_both("mirror_kr%g" % kr)
    display.Reflectivity = [kr, kr, kr]
    display.Representation = "Phong Surface"
    phong = li_views.shot(view, "PhongSurfaceBlocks_mirror_kr%g.phong" % kr)
    expected = surface.copy()
    for block, alpha in ALPHA.items():
        expected[inside[block]] = numpy.minimum(surface[inside[block]] + alpha * kr * e0, 1.0)
    clamped = int(numpy.count_nonzero((surface[inside[0]] + kr * e0 > 1.0).any(axis=1)))
    print("mirror kr %g, E0 %.4f (sRGB %d), %d opaque pixels clamped; against Surface + alpha kr E0:"
          % (kr, e0, E0_SRGB, clamped))
    for where, mask, bound in (("opaque block", inside[0], MAX_MIRROR), ("translucent block", inside[1],
                               MAX_MIRROR_TRANSLUCENT), ("background", outside, MAX_MIRROR)):
        d = li_views.difference(phong, expected, mask)
        print("  %s: %d pixels, max %.2f/255 (bound %.1f/255)"
              % (where, int(numpy.count_nonzero(mask)), d, bound))
        check(d <= bound + 1e-6, "mirror kr %g, %s: Phong differs from Surface + alpha kr E0 by %.2f/255"
              % (kr, where, d))
    if kr == 1.0:
        check(clamped > 0, "mirror kr 1: the opaque block saturates somewhere (the clamp is tested)")
display.Reflectivity = [0.0, 0.0, 0.0]

del view
finish()
