#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""python3 Testing/Fuzz/MakeSeeds.py: writes the hand-made seed input of each
fuzz target, regressions/<target>/seed-*, in the byte format FuzzInput.h
decodes (FuzzMesh.h for the VTK targets). CTest replays them with the past
findings (Fuzz.<target>.Regressions) and Scripts/fuzz.sh starts from them.
Each seed takes its target's main path on a small valid scene, with one or
two bad elements the target must count:

- FuzzPointNormals: a closed octahedron (float points, Max weighting, double
  sums), a lone point and a degenerate face.
- FuzzPhongShading: a distant, a point and a spot light, a material, and
  surface points facing, grazing and facing away from the lights.
- FuzzReflectionField: 24 float points and normals (one zero, one NaN), a
  distant and a point light, split into ranges at point 7.
- FuzzSurfaceNormals: the octahedron with one face wound the wrong way, a
  lone vertex cell and a line; Max weighting, splitting, consistency,
  auto-orientation, point and cell normals.
- FuzzReflectionVectors: the octahedron with its normals, a distant, a point
  and a spot scene light, every output array asked for.
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


class Bytes:
    """The inverse of FuzzInput: each method appends what its reader reads."""

    def __init__(self):
        self.data = bytearray()

    def byte(self, v):
        self.data += struct.pack("<B", v)

    def boolean(self, b):
        self.byte(1 if b else 0)

    def below(self, k):
        """FuzzInput::Below(n) reads a uint16 and takes it modulo n."""
        self.data += struct.pack("<H", k)

    def plausible(self, v):
        """A value of the 1/64 grid in [-4, 4] (kind byte < 192)."""
        k = round(v * 64)
        assert k == v * 64 and -256 <= k <= 256, v
        self.byte(0)
        self.below(k + 256)

    def nan(self):
        self.byte(198)  # kind >= 192, kind % 12 == 6: NaN

    def non_negative(self, v, scale=1.0):
        """FuzzInput::PlausibleNonNegative(scale) = |plausible| * scale / 4."""
        self.plausible(4 * v / scale)

    def vector(self, v):
        for x in v:
            self.plausible(x)


OCTAHEDRON = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
OCTAHEDRON_FACES = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
LONE = (0.5, 0.5, 0.5)


def point_normals():
    b = Bytes()
    b.boolean(False)  # float points
    points = OCTAHEDRON + [LONE]
    b.below(len(points))
    for p in points:
        b.vector(p)
    faces = OCTAHEDRON_FACES + [(0, 0, 2)]  # the last one degenerate
    b.below(len(faces))
    for face in faces:
        b.below(len(face) - 1)  # size = 1 + Below(6)
        for i in face:
            b.byte(0)  # an ordinary id
            b.below(i)
    b.below(3)  # NormalWeighting::Max
    b.boolean(True)  # double sums
    return b.data


def phong_shading():
    b = Bytes()
    lights = [  # type, ambient, diffuse, specular, position, direction, attenuation, cos cutoff, exponent
        (0, (0.25, 0.25, 0.25), (1, 1, 1), (1, 1, 1), (0, 0, 0), (0.5, 0.5, 1), (1, 0, 0), 0, 0),
        (1, (0, 0, 0), (1, 0.75, 0.5), (1, 1, 1), (2, 0, 2), (0, 0, 1), (1, 0.25, 0.0625), 0, 0),
        (2, (0, 0, 0), (0.5, 0.5, 1), (0.5, 0.5, 0.5), (0, 2, 2), (0, -0.5, -0.5), (1, 0, 0), 0.75, 4),
    ]
    b.below(len(lights))
    for kind, ambient, diffuse, specular, position, direction, attenuation, cutoff, exponent in lights:
        b.below(kind)  # li::LightType: Distant, Point, Spot
        for colour in (ambient, diffuse, specular):
            for c in colour:
                b.non_negative(c)
        b.vector(position)
        b.vector(direction)
        for a in attenuation:
            b.non_negative(a)
        b.non_negative(cutoff)
        b.non_negative(exponent, 128)
    for colour in ((0.25, 0.125, 0.0625), (0.75, 0.5, 0.25), (0.5, 0.5, 0.5)):  # ka, kd, ks
        for c in colour:
            b.non_negative(c)
    b.non_negative(39.0625, 1e4)  # shininess
    for c in (0.25, 0.25, 0.25):  # global ambient
        b.non_negative(c)
    b.boolean(False)  # Phong
    b.boolean(True)  # clamp
    b.boolean(False)  # one-sided
    for position, normal, to_eye in (((0, 0, 1), (0, 0, 1), (0, 0, 1)), ((1, 0, 0), (1, 0, 0), (0, 0, 1)),
                                     ((0, 1, 0), (0, 1, 0.5), (0, 0.5, 1)), ((0, 0, -1), (0, 0, -1), (0, 0, 1)),
                                     ((0.5, 0.5, 0.5), (0.5, 0.5, 0.5), (-0.5, 0.5, 1))):
        b.vector(position)
        b.vector(normal)
        b.vector(to_eye)
    return b.data


def reflection_field():
    b = Bytes()
    b.boolean(False)  # float
    n = 24
    b.below(n)
    for k in range(n):
        p = ((k % 4) * 0.5 - 0.75, ((k // 4) % 3) * 0.5 - 0.5, (k // 12) * 0.5 - 0.25)
        for c in range(3):  # normals[i] and points[i] alternate
            if k == 9:
                b.nan()
            else:
                b.plausible(0 if k == 5 else p[c])
            b.plausible(p[c])
    b.below(2)  # lights
    b.boolean(True)  # distant
    b.vector((0, 0, 0))
    b.vector((1, 1, 1))
    b.boolean(False)  # positional
    b.vector((2, 1, 3))
    b.vector((0, 0, 1))
    b.boolean(False)  # perspective
    b.vector((0, 0, 4))  # eye
    b.below(7)  # split
    return b.data


def mesh(b, faces, extra_cells):
    """DecodeMesh's bytes: float points, the octahedron and the lone point, cells."""
    b.boolean(False)  # float points
    points = OCTAHEDRON + [LONE]
    b.below(len(points))
    for p in points:
        b.vector(p)
    b.below(len(faces) + len(extra_cells))
    for kind, ids in [(3, face) for face in faces] + extra_cells:
        b.below(kind)  # 0 vertex, 1 line, 2 strip, else polygon
        b.below(len(ids) - 1)
        for i in ids:
            b.below(i)
    return points


def surface_normals():
    b = Bytes()
    b.below(3)  # MAX
    b.byte(0)  # point normals
    b.boolean(True)  # cell normals
    b.boolean(True)  # splitting
    b.below(30)  # feature angle
    b.boolean(True)  # consistency
    b.boolean(True)  # auto-orient
    b.boolean(False)  # no flip
    b.boolean(True)  # non-manifold traversal
    b.below(2)  # DEFAULT_PRECISION
    b.boolean(True)  # report invalid
    b.data += bytes(16 - len(b.data))
    faces = list(OCTAHEDRON_FACES)
    faces[3] = faces[3][::-1]  # wound the wrong way: consistency turns it
    mesh(b, faces, [(0, (6,)), (1, (0, 1))])
    return b.data


def reflection_vectors():
    b = Bytes()
    points = mesh(b, OCTAHEDRON_FACES, [])
    b.boolean(False)  # float normals
    for p in points:
        b.vector(p)
    lights = [  # positional, position, cone (as 90 * x if the flag, else 30 * x), exponent / 16, attenuation
        (False, (1, 1, 2), (False, 3), 0.125, (1, 0, 0)),
        (True, (2, 0, 2), (True, 1), 0, (1, 0.25, 0.0625)),
        (True, (0, 2, 2), (False, 1), 0.25, (1, 0, 0)),
    ]
    b.below(len(lights))
    for positional, position, (scaled, cone), exponent, attenuation in lights:
        b.below(2)  # scene light
        b.boolean(positional)
        b.vector(position)
        b.vector((0, 0, 0))  # focal point
        b.boolean(scaled)
        (b.non_negative if scaled else b.plausible)(cone)
        b.plausible(exponent)
        b.non_negative(attenuation[0])
        b.non_negative(attenuation[1])
        b.plausible(attenuation[2])
        b.non_negative(0.25)  # ambient (x, 0.1, z)
        b.non_negative(0.25)
        b.non_negative(1)  # diffuse (x, 1, z)
        b.plausible(0.5)
        b.non_negative(0.75)  # specular (1, y, 1)
        b.byte(0)  # intensity 1
        b.byte(0)  # on
    b.vector((0, 0, 0))  # eye, + 5 in z
    b.boolean(True)  # view reflection
    b.byte(0)  # NdotL
    b.boolean(True)  # report invalid
    b.below(2)  # DEFAULT_PRECISION
    b.non_negative(0.25)  # ambient
    b.non_negative(0.5)  # specular
    b.boolean(True)  # shininess from the property
    b.below(0)  # Phong
    b.boolean(False)  # one-sided
    b.boolean(True)  # 8-bit colours too
    b.non_negative(0.25)  # global ambient (x, 0.2, 0.1)
    return b.data


if __name__ == "__main__":
    for target, name, make in (("FuzzPointNormals", "seed-octahedron", point_normals),
                               ("FuzzPhongShading", "seed-three-lights", phong_shading),
                               ("FuzzReflectionField", "seed-24-points", reflection_field),
                               ("FuzzSurfaceNormals", "seed-octahedron", surface_normals),
                               ("FuzzReflectionVectors", "seed-octahedron-three-lights", reflection_vectors)):
        folder = os.path.join(HERE, "regressions", target)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, name), "wb") as f:
            f.write(make())
        print("wrote", os.path.join("regressions", target, name))
