# pvbatch TestPluginFilters.py: Surface Normals, Reflection Vectors and Phong
# Shading (CPU), with its environment term, through paraview.simple, checked
# against analytic answers.
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from li_testing import check, finish  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
import numpy  # noqa: E402

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())


def fetch(proxy):
    return dsa.WrapDataObject(servermanager.Fetch(proxy))


def degrees(a, b):
    cross = numpy.linalg.norm(numpy.cross(a, b), axis=1)
    return numpy.degrees(numpy.arctan2(cross, numpy.sum(a * b, axis=1)))


# --- Surface Normals on a sphere: Max weighting against (p - c)/|p - c| ----
sphere = Sphere(Radius=2.0, Center=[0.5, 0.0, -1.0], ThetaResolution=96, PhiResolution=49)
normals = WeightedSurfaceNormals(Input=sphere)
normals.Splitting = 0
normals.UpdatePipeline()
data = fetch(normals)
p = numpy.array(data.Points, dtype=numpy.float64)
n = numpy.array(data.PointData["Normals"], dtype=numpy.float64)
exact = p - numpy.array([0.5, 0.0, -1.0])
exact /= numpy.linalg.norm(exact, axis=1)[:, None]
error = degrees(n, exact)
print("Surface Normals (Max) on a 96x49 sphere: mean %.3g, max %.3g degrees over %d points"
      % (error.mean(), error.max(), len(p)))
check(error.max() <= 1e-3, "Max-weighted normals within 1e-3 degrees (got %.3g)" % error.max())
normals.WeightingMode = "Uniform"
normals.UpdatePipeline()
uniform = degrees(numpy.array(fetch(normals).PointData["Normals"], dtype=numpy.float64), exact)
print("Surface Normals (Uniform): mean %.3g, max %.3g degrees" % (uniform.mean(), uniform.max()))
check(uniform.max() > error.max(), "Uniform weighting is less accurate than Max on a sphere")
normals.WeightingMode = "Max"

# --- Reflection Vectors on the plane z = 0, light at 45 degrees -------------
plane = Plane(XResolution=4, YResolution=4)
flat = WeightedSurfaceNormals(Input=plane)
flat.UpdatePipeline()
view = CreateRenderView()
light = AddLight(view=view)
light.Coords = "Scene"
light.Type = "Directional"
light.Position = [1.0, 0.0, 1.0]
light.FocalPoint = [0.0, 0.0, 0.0]
reflection = ReflectionVectors(Input=flat, Lights=[light])
reflection.EyePosition = [0.0, 0.0, 100.0]
reflection.EyeFocalPoint = [0.0, 0.0, 0.0]
reflection.UpdatePipeline()
out = fetch(reflection)
r = numpy.array(out.PointData["Reflection_0"])
s = math.sqrt(0.5)
check(numpy.abs(r - numpy.array([-s, 0.0, s])).max() < 1e-6, "Reflection_0 = (-1, 0, 1)/sqrt 2")
check(numpy.abs(numpy.array(out.PointData["NdotL_0"]) - s).max() < 1e-6, "NdotL_0 = cos 45")
# v = (0,0,100) - p: r.v = cos of the angle between r and v.
pts = numpy.array(out.Points, dtype=numpy.float64)
v = numpy.array([0.0, 0.0, 100.0]) - pts
v /= numpy.linalg.norm(v, axis=1)[:, None]
check(numpy.abs(numpy.array(out.PointData["RdotV_0"]) - numpy.sum(r * v, axis=1)).max() < 1e-6,
      "RdotV_0 = r.v")
check("Normals" in out.PointData.keys(), "input arrays are kept")

# The same through the view: localillumination.UseViewLighting takes the
# view's lights and camera.
import localillumination  # noqa: E402  (the plugin's Python module)
view.CameraPosition = [0.0, 0.0, 100.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
viaView = localillumination.UseViewLighting(ReflectionVectors(Input=flat), view)
viaView.UpdatePipeline()
check(numpy.abs(numpy.array(fetch(viaView).PointData["RdotV_0"]) - numpy.array(out.PointData["RdotV_0"])).max()
      < 1e-12, "UseViewLighting gives the view's lights and camera")

# --- Phong Shading (CPU): kd Ld cos45 + ks Ls (r.v)^alpha -------------------
light.DiffuseColor = [1.0, 0.5, 0.25]
light.SeparateSpecularColor = 1  # white, the default Specular Color, instead of the light's colour
light.SpecularColor = [1.0, 1.0, 1.0]
shading = PhongShadingCPU(Input=flat, Lights=[light])
shading.EyePosition = [0.0, 0.0, 100.0]
shading.Diffuse = 0.8
shading.DiffuseColor = [1.0, 1.0, 1.0]
shading.Specular = 0.5
shading.Shininess = 4.0
shading.UpdatePipeline()
color = numpy.array(fetch(shading).PointData["PhongColor"], dtype=numpy.float64)
rv = numpy.sum(r * v, axis=1)
expected = (0.8 * numpy.array([1.0, 0.5, 0.25])[None, :] * s
            + 0.5 * numpy.maximum(rv, 0.0)[:, None] ** 4.0)
check(numpy.abs(color - numpy.clip(expected, 0, 1)).max() < 1e-6,
      "PhongColor = kd Ld cos45 + ks Ls (r.v)^4 (max error %.3g)" % numpy.abs(color - expected).max())
light.AmbientColor = [0.2, 0.2, 0.2]
shading.Ambient = 0.5
shading.GlobalAmbient = [0.1, 0.0, 0.0]
shading.UpdatePipeline()
ambient = numpy.array(fetch(shading).PointData["PhongColor"], dtype=numpy.float64) - color
check(numpy.abs(ambient - numpy.array([0.15, 0.1, 0.1])[None, :]).max() < 1e-6,
      "ambient = ka (G + La) = 0.5 ((0.1,0,0) + 0.2)")

# --- The environment term kr E(r_v): a constant environment E0 -------------
# A 4x2 float image of one colour, written as .vti and read back by
# XMLImageDataReader, is the Environment input: PhongColor gains exactly
# kr E0 (bilinear interpolation of equal texels is exact), and Reflection
# Vectors' EnvironmentColor is E0 at every point.
import shutil  # noqa: E402
import tempfile  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk  # noqa: E402

e0 = numpy.array([0.25, 0.5, 0.125])
kr = numpy.array([0.5, 1.0, 0.25])
image = vtkImageData()
image.SetDimensions(4, 2, 1)
texels = numpy_to_vtk(numpy.tile(e0.astype(numpy.float32), (8, 1)), deep=1)
texels.SetName("Radiance")
image.GetPointData().SetScalars(texels)
folder = tempfile.mkdtemp()
path = os.path.join(folder, "constant_environment.vti")
writer = vtkXMLImageDataWriter()
writer.SetFileName(path)
writer.SetInputData(image)
check(writer.Write() == 1, "the constant environment was written")
environment = XMLImageDataReader(FileName=[path])
shading.Clamp = 0
shading.UpdatePipeline()
phong = numpy.array(fetch(shading).PointData["PhongColor"], dtype=numpy.float64)
shading.Environment = environment
shading.UpdatePipeline()
unchanged = numpy.array(fetch(shading).PointData["PhongColor"], dtype=numpy.float64)
check(numpy.array_equal(unchanged, phong), "with Reflectivity 0 the Environment changes nothing")
shading.Reflectivity = list(kr)
shading.UpdatePipeline()
mirrored = fetch(shading)
term = numpy.array(mirrored.PointData["PhongColor"], dtype=numpy.float64) - phong
check(numpy.abs(term - kr[None, :] * e0[None, :]).max() < 1e-6,
      "PhongColor = Phong + kr E0 (max error %.3g)" % numpy.abs(term - kr * e0).max())
check("Normals" in mirrored.PointData.keys(), "input arrays are kept with the environment")
shading.Clamp = 1
shading.UpdatePipeline()
clamped = numpy.array(fetch(shading).PointData["PhongColor"], dtype=numpy.float64)
check(numpy.abs(clamped - numpy.clip(phong + kr * e0, 0, 1)).max() < 1e-6,
      "with Clamp, clamp(Phong + kr E0)")
# paraview.simple first connects a new filter to the active source (here the
# environment reader, whose 3-component Radiance would then become the
# default Normals selection) before applying Input=flat: make flat active.
SetActiveSource(flat)
mirror = ReflectionVectors(Input=flat, Lights=[light], Environment=environment)
check(mirror.Normals[1] == "Normals", "the Normals selection is the input's normals")
mirror.EyePosition = [0.0, 0.0, 100.0]
mirror.GenerateEnvironmentColor = 1
mirror.UpdatePipeline()
seen = numpy.array(fetch(mirror).PointData["EnvironmentColor"], dtype=numpy.float64)
check(numpy.abs(seen - e0[None, :]).max() == 0.0, "EnvironmentColor = E0 at every point")
Delete(mirror)
Delete(shading)
Delete(environment)
shutil.rmtree(folder)

del view
finish()
