# pvpython / pvbatch TestPythonClasses.py: the wrapped classes in Python after
# LoadPlugin (no PYTHONPATH: the plugin puts the package localillumination on
# sys.path and imports it).
# 1. A proxy's GetClientSideObject() is the filter's own class, with its methods.
# 2. Every filter's Set/Get pairs (enumerated from the wrapped classes, at
#    least the documented ones, with their documented defaults) read back what
#    was set, and clamped setters clamp.
# 3. Output arrays, read with vtkmodules.util.numpy_support, against analytic
#    values: sphere normals, reflection vectors, the Phong colour.
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from li_testing import check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkObjectBase  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkSphere  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
from vtkmodules.vtkParallelCore import vtkDummyController  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkCamera, vtkLight, vtkLightCollection, vtkProperty, vtkRenderer, vtkTexture  # noqa: E402

simple.LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False)

# --- 1. Client-side objects of proxies, before any import of ours ------------
# (the plugin imported the package when it loaded: the classes are registered
# before the first proxy's object reaches Python)
sphere_proxy = simple.Sphere()
proxies = {
    "vtkSurfaceNormals": simple.WeightedSurfaceNormals(Input=sphere_proxy),
    "vtkImplicitNormals": simple.ImplicitNormals(Input=sphere_proxy),
    "vtkPhongLobeSource": simple.PhongLobe(),
}
proxies["vtkReflectionVectors"] = simple.ReflectionVectors(Input=proxies["vtkSurfaceNormals"])
proxies["vtkPhongShading"] = simple.PhongShadingCPU(Input=proxies["vtkSurfaceNormals"])
objects = {name: proxy.GetClientSideObject() for name, proxy in proxies.items()}

import localillumination  # noqa: E402
from localillumination import (vtkCompositePhongMapper, vtkImplicitNormals, vtkLightingAlgorithm,  # noqa: E402
                               vtkPhongLobeSource, vtkPhongMapper, vtkPhongSettings, vtkPhongShading,
                               vtkReflectionVectors, vtkSurfaceNormals)
from localillumination.modules.LocalIlluminationFilters import vtkSurfaceNormals as module_class  # noqa: E402

check("PYTHONPATH" not in os.environ or "localillumination" not in os.environ["PYTHONPATH"],
      "the test runs without the package on PYTHONPATH")
print("localillumination from", localillumination.__file__)
check(os.path.dirname(os.path.dirname(localillumination.__file__)) in sys.path,
      "the plugin put the package's directory on sys.path")
check(module_class is vtkSurfaceNormals, "localillumination.vtkSurfaceNormals is the module's class")
check(callable(getattr(localillumination, "UseViewLighting", None)), "the plugin's helper UseViewLighting is there")
for name, obj in objects.items():
    cls = getattr(localillumination, name)
    check(type(obj) is cls, "%s proxy's client-side object is %s (got %s)" % (name, cls, type(obj)))
normals_object = objects["vtkSurfaceNormals"]
check(hasattr(normals_object, "GetFeatureAngle"), "the Surface Normals object has GetFeatureAngle")
proxies["vtkSurfaceNormals"].FeatureAngle = 45.0
proxies["vtkSurfaceNormals"].WeightingMode = "Uniform"
proxies["vtkSurfaceNormals"].UpdateVTKObjects()
check(normals_object.GetFeatureAngle() == 45.0, "FeatureAngle 45 set on the proxy reads back from the object (%s)"
      % normals_object.GetFeatureAngle())
check(normals_object.GetWeightingMode() == vtkSurfaceNormals.UNIFORM and
      normals_object.GetWeightingModeAsString() == "uniform",
      "Weighting Mode Uniform on the proxy is UNIFORM on the object (%s)" % normals_object.GetWeightingModeAsString())
proxies["vtkReflectionVectors"].ComputeViewReflection = 1
proxies["vtkReflectionVectors"].UpdateVTKObjects()
check(objects["vtkReflectionVectors"].GetComputeViewReflection() is True,
      "Compute View Reflection on the proxy reads back from vtkReflectionVectors")

# --- 2. Set/Get pairs ---------------------------------------------------------
SINGLE, DOUBLE, DEFAULT = 0, 1, 2  # vtkAlgorithm's precisions
LIGHTING = {"Lights": None, "Renderer": None, "Camera": None, "EyePosition": (0.0, 0.0, 1.0),
            "EyeFocalPoint": (0.0, 0.0, 0.0), "EyeViewUp": (0.0, 1.0, 0.0), "ReportInvalid": False,
            "ReuseOutputArrays": True, "EnvironmentTexture": None, "EnvironmentUp": (0.0, 1.0, 0.0),
            "EnvironmentRight": (1.0, 0.0, 0.0), "MaximumEnvironmentSize": 0}
SETTINGS = {"Shininess": -1.0, "SpecularModel": 0, "Interpolation": 0, "Clamp": vtkPhongSettings.CLAMP_AUTOMATIC,
            "UseGlobalAmbient": False, "GlobalAmbient": (0.0, 0.0, 0.0), "Specialization": True,
            "MaximumNumberOfLights": 64, "Reflectivity": (0.0, 0.0, 0.0), "EnvironmentTexture": None,
            "MaximumEnvironmentSize": 0}
# The documented properties and their documented defaults ("object": a default
# object is created by the filter).
DOCUMENTED = {
    vtkSurfaceNormals: {"WeightingMode": 3, "ComputePointNormals": True, "ComputeCellNormals": False,
                        "Splitting": True, "FeatureAngle": 30.0, "Consistency": True, "AutoOrientNormals": False,
                        "FlipNormals": False, "NonManifoldTraversal": True, "OutputPrecision": DEFAULT,
                        "ReportInvalid": False, "NumberOfThreads": 0, "SeamExchange": True,
                        "SeamTolerance": 1e-6},
    vtkReflectionVectors: dict(LIGHTING, ComputeReflection=True, ComputeNdotL=True, ComputeRdotV=True,
                               ComputeViewReflection=False, OutputPrecision=DEFAULT,
                               GenerateEnvironmentColor=False),
    vtkPhongShading: dict(LIGHTING, Property="object", ShininessOverride=-1.0, GlobalAmbient=(0.0, 0.0, 0.0),
                          SpecularModel=0, Clamp=True, TwoSided=False, GenerateUnsignedCharColors=False,
                          Reflectivity=(0.0, 0.0, 0.0)),
    vtkImplicitNormals: {"ImplicitFunction": None, "FlipNormals": False, "ReportInvalid": False,
                         "OutputPrecision": DEFAULT},
    vtkPhongLobeSource: {"LightDirection": (1.0, 0.0, 1.0), "Normal": (0.0, 0.0, 1.0), "Shininess": 10.0,
                         "Origin": (0.0, 0.0, 0.0), "Scale": 1.0, "ThetaResolution": 64, "PhiResolution": 64,
                         "ClipBelowSurface": True},
    vtkPhongSettings: SETTINGS,
    vtkPhongMapper: {"Settings": "object"},
    vtkCompositePhongMapper: {"Settings": "object"},
}
# Clamped setters that are not vtkSetClampMacro (no GetXMinValue): their documented ranges.
RANGES = {}
OBJECT_VALUES = {"Lights": vtkLightCollection, "Renderer": vtkRenderer, "Camera": vtkCamera,
                 "Property": vtkProperty, "ImplicitFunction": vtkSphere, "EnvironmentTexture": vtkTexture,
                 "Controller": vtkDummyController, "Settings": vtkPhongSettings}
# Object properties that Set(None) gives a new default object (a mapper's settings).
NONE_GIVES_DEFAULT = {"Settings": vtkPhongSettings}


def own_pairs(cls):
    """Names X with SetX and GetX, SetX declared by cls or one of its LocalIllumination bases."""
    names = set()
    for klass in cls.__mro__:
        if not klass.__module__.startswith("localillumination."):
            continue
        for key in vars(klass):
            if key.startswith("Set") and hasattr(cls, "Get" + key[3:]):
                names.add(key[3:])
    return names


def get(obj, name):
    getter = getattr(obj, "Get" + name)
    try:
        return getter()
    except TypeError:  # void GetX(double rgb[3]) const: fills its argument
        value = [0.0, 0.0, 0.0]
        getter(value)
        return tuple(value)


def set_(obj, name, value):
    setter = getattr(obj, "Set" + name)
    if isinstance(value, tuple):
        setter(*value)
    else:
        setter(value)


def clamp_range(obj, name):
    """(low, high) functions of a clamped setter, or (None, None)."""
    if name in RANGES:
        return (lambda: RANGES[name][0]), (lambda: RANGES[name][1])
    return getattr(obj, "Get%sMinValue" % name, None), getattr(obj, "Get%sMaxValue" % name, None)


def other_value(obj, name, current):
    """A valid value different from current (within a clamp range if any)."""
    low, high = clamp_range(obj, name)
    if isinstance(current, bool):
        return not current
    if isinstance(current, (int, float)):
        value = current + (1 if isinstance(current, int) else 1.5)
        if high is not None and value > high():
            value = current - (1 if isinstance(current, int) else 1.5)
        if low is not None and value < low():
            value = low() if low() != current else high()
        return value
    if isinstance(current, tuple):
        return tuple(c + 0.25 * (i + 1) for i, c in enumerate(current))
    raise TypeError("no test value for %s = %r" % (name, current))


def check_pairs(cls):
    obj = cls()
    pairs = own_pairs(cls)
    documented = DOCUMENTED[cls]
    missing = sorted(set(documented) - pairs)
    check(not missing, "%s: documented properties without a Set/Get pair in Python: %s" % (cls.__name__, missing))
    keep = []  # objects set on obj (the renderer is a weak reference)
    for name in sorted(pairs):
        current = get(obj, name)
        if name in documented:
            default = documented[name]
            if default == "object":
                check(isinstance(current, vtkObjectBase), "%s.Get%s() is an object by default (got %r)"
                      % (cls.__name__, name, current))
            else:
                check(current == default, "%s.Get%s() default %r (got %r)" % (cls.__name__, name, default, current))
        if name in OBJECT_VALUES or isinstance(current, vtkObjectBase):
            value = OBJECT_VALUES[name]()
            keep.append(value)
            set_(obj, name, value)
            check(get(obj, name) is value, "%s.Set%s(object) reads back the object" % (cls.__name__, name))
            set_(obj, name, None)
            if name in NONE_GIVES_DEFAULT:
                fresh = get(obj, name)
                check(isinstance(fresh, NONE_GIVES_DEFAULT[name]) and fresh is not value,
                      "%s.Set%s(None) gives a new default object (got %r)" % (cls.__name__, name, fresh))
            else:
                check(get(obj, name) is None, "%s.Set%s(None) reads back None" % (cls.__name__, name))
            continue
        value = other_value(obj, name, current)
        set_(obj, name, value)
        got = get(obj, name)
        check(got == value, "%s.Set%s(%r) reads back %r" % (cls.__name__, name, value, got))
        low, high = clamp_range(obj, name)
        if low is not None and high is not None:
            set_(obj, name, low() - 1)
            check(get(obj, name) == low(), "%s.Set%s below %r clamps (got %r)" % (cls.__name__, name, low(),
                                                                                 get(obj, name)))
            if high() < min(1e30, 2**31 - 1):  # no value above VTK_INT_MAX or VTK_DOUBLE_MAX to set
                set_(obj, name, high() + 1)
                check(get(obj, name) == high(), "%s.Set%s above %r clamps (got %r)" % (cls.__name__, name, high(),
                                                                                      get(obj, name)))
        for suffix, expected in (("On", True), ("Off", False)):
            toggle = getattr(obj, name + suffix, None)
            if toggle is not None and isinstance(current, bool):
                toggle()
                check(get(obj, name) is expected, "%s.%s%s() gives %r" % (cls.__name__, name, suffix, expected))
    print("%s: %d Set/Get pairs checked: %s" % (cls.__name__, len(pairs), ", ".join(sorted(pairs))))
    return obj


for cls in DOCUMENTED:
    check_pairs(cls)

# One settings object, shared: two mappers given one read the same values.
shared = vtkPhongSettings()
polydata_mapper, composite_mapper = vtkPhongMapper(), vtkCompositePhongMapper()
polydata_mapper.SetSettings(shared)
composite_mapper.SetSettings(shared)
shared.SetShininess(500.0)
check(polydata_mapper.GetSettings().GetShininess() == 500.0 and composite_mapper.GetSettings() is shared,
      "mappers given one vtkPhongSettings share it")
# The Phong Surface's properties set the representation's one settings object.
display = simple.Show(proxies["vtkSurfaceNormals"])
display.Representation = "Phong Surface"
display.PhongShininess = 250.0
display.ClampColor = "On"
display.UpdateVTKObjects()
representation = display.GetClientSideObject().GetActiveRepresentation()
settings = representation.GetPhongSettings()
check(isinstance(settings, vtkPhongSettings) and settings.GetShininess() == 250.0 and
      settings.GetClamp() == vtkPhongSettings.CLAMP_ON,
      "Phong Shininess 250 and Clamp Color On reach the representation's vtkPhongSettings (%s, %s)"
      % (settings.GetShininess(), settings.GetClamp()))
simple.Delete(display)
del display

# vtkPhongShading's material setters forward to its vtkProperty.
shading = vtkPhongShading()
for name, value in (("Ambient", 0.25), ("Diffuse", 0.5), ("Specular", 0.75), ("SpecularPower", 42.0),
                    ("AmbientColor", (0.1, 0.2, 0.3)), ("DiffuseColor", (0.4, 0.5, 0.6)),
                    ("SpecularColor", (0.7, 0.8, 0.9))):
    set_(shading, name, value)
    got = get(shading.GetProperty(), name)
    check(numpy.allclose(got, value, rtol=0, atol=1e-12), "vtkPhongShading.Set%s(%r) sets the property's (%r)"
          % (name, value, got))
# AddLight / RemoveAllLights (vtkLightingAlgorithm).
reflection = vtkReflectionVectors()
check(isinstance(reflection, vtkLightingAlgorithm), "vtkReflectionVectors is a vtkLightingAlgorithm")
first, second = vtkLight(), vtkLight()
reflection.AddLight(first)
reflection.AddLight(second)
lights = reflection.GetLights()
check(lights is not None and lights.GetNumberOfItems() == 2 and lights.GetItemAsObject(1) is second,
      "AddLight twice gives a collection of the two lights")
reflection.RemoveAllLights()
check(reflection.GetLights() is not None and reflection.GetLights().GetNumberOfItems() == 0,
      "RemoveAllLights leaves an empty collection")

# --- 3. Output arrays against analytic values ---------------------------------
RADIUS, CENTER = 2.0, numpy.array([0.5, 0.0, -1.0])
source = vtkSphereSource()
source.SetRadius(RADIUS)
source.SetCenter(*CENTER)
source.SetThetaResolution(96)
source.SetPhiResolution(49)
normals = vtkSurfaceNormals()
normals.SetInputConnection(source.GetOutputPort())
normals.SetSplitting(False)
normals.Update()
mesh = normals.GetOutput()
p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(numpy.float64)
n = vtk_to_numpy(mesh.GetPointData().GetNormals()).astype(numpy.float64)
exact = (p - CENTER) / RADIUS
angle = numpy.degrees(numpy.arctan2(numpy.linalg.norm(numpy.cross(n, exact), axis=1), numpy.sum(n * exact, axis=1)))
# The points are float: |p - c|/r is 1 only to float precision, and the Max
# weighting is exact on a sphere, so the normals are as accurate as the
# points (measured: max 1.2e-4 degrees on this mesh).
print("sphere normals against (p - c)/r: max %.3g degrees, |n| - 1 max %.2g, %d points"
      % (angle.max(), numpy.abs(numpy.linalg.norm(n, axis=1) - 1).max(), len(p)))
check(mesh.GetNumberOfPoints() == source.GetOutput().GetNumberOfPoints(), "Splitting off keeps the points")
check(angle.max() <= 5e-4, "sphere normals = (p - c)/r within 5e-4 degrees (max %.3g)" % angle.max())
check(numpy.abs(numpy.linalg.norm(n, axis=1) - 1).max() <= 1e-6, "unit normals")

EYE = numpy.array([0.0, 0.0, 10.0])
distant = vtkLight()
distant.SetLightTypeToSceneLight()
distant.SetPositional(False)
distant.SetPosition(1.0, 2.0, 2.0)
distant.SetFocalPoint(0.0, 0.0, 0.0)
distant.SetColor(1.0, 0.9, 0.8)
distant.SetAmbientColor(0.2, 0.2, 0.2)
distant.SetIntensity(0.9)
point = vtkLight()
point.SetLightTypeToSceneLight()
point.SetPositional(True)
point.SetConeAngle(180.0)
point.SetPosition(3.0, -1.0, 2.0)
point.SetColor(0.4, 0.6, 1.0)
point.SetAttenuationValues(1.0, 0.1, 0.02)


def unit(v):
    return v / numpy.linalg.norm(v, axis=-1, keepdims=True)


def to_lights(points):
    """l_i at each point: towards the light (distant: constant)."""
    return [numpy.broadcast_to(unit(numpy.array(distant.GetPosition())), points.shape),
            unit(numpy.array(point.GetPosition()) - points)]


reflection = vtkReflectionVectors()
reflection.SetInputConnection(normals.GetOutputPort())
reflection.AddLight(distant)
reflection.AddLight(point)
reflection.SetEyePosition(*EYE)
reflection.SetOutputPrecision(DOUBLE)
reflection.Update()
out = reflection.GetOutput().GetPointData()
nu = unit(n)
v = unit(EYE - p)
for i, l in enumerate(to_lights(p)):
    ndotl = numpy.sum(nu * l, axis=1)
    expected = 2.0 * ndotl[:, None] * nu - l  # r = 2(l.n)n - l
    r = vtk_to_numpy(out.GetArray("Reflection_%d" % i))
    check(out.GetArray("Reflection_%d" % i).GetDataType() == 11, "Reflection_%d is double (OutputPrecision)" % i)
    err_r = numpy.abs(r - expected).max()
    err_n = numpy.abs(vtk_to_numpy(out.GetArray("NdotL_%d" % i)) - ndotl).max()
    err_v = numpy.abs(vtk_to_numpy(out.GetArray("RdotV_%d" % i)) - numpy.sum(expected * v, axis=1)).max()
    print("light %d: |r - (2(l.n)n - l)| max %.2g, NdotL %.2g, RdotV %.2g" % (i, err_r, err_n, err_v))
    check(err_r <= 1e-9, "Reflection_%d = 2(l.n)n - l within 1e-9 (max %.2g)" % (i, err_r))
    check(err_n <= 1e-9, "NdotL_%d = l.n within 1e-9 (max %.2g)" % (i, err_n))
    check(err_v <= 1e-9, "RdotV_%d = r.v within 1e-9 (max %.2g)" % (i, err_v))

shading = vtkPhongShading()
shading.SetInputConnection(normals.GetOutputPort())
shading.AddLight(distant)
shading.AddLight(point)
shading.SetEyePosition(*EYE)
shading.SetAmbient(0.3)
shading.SetAmbientColor(1.0, 0.5, 0.25)
shading.SetDiffuse(0.6)
shading.SetDiffuseColor(0.8, 0.5, 0.3)
shading.SetSpecular(0.4)
shading.SetSpecularColor(1.0, 1.0, 1.0)
shading.SetSpecularPower(30.0)
shading.SetGlobalAmbient(0.05, 0.05, 0.1)
shading.ClampOff()
shading.Update()
color = vtk_to_numpy(shading.GetOutput().GetPointData().GetArray("PhongColor")).astype(numpy.float64)
prop = shading.GetProperty()
ka = prop.GetAmbient() * numpy.array(prop.GetAmbientColor())
kd = prop.GetDiffuse() * numpy.array(prop.GetDiffuseColor())
ks = prop.GetSpecular() * numpy.array(prop.GetSpecularColor())
alpha = prop.GetSpecularPower()
# I = ka G + sum ka La + sum att (kd Ld max(0, n.l) + ks Ls max(0, r.v)^alpha), nothing but ambient where n.l <= 0
expected = numpy.broadcast_to(ka * numpy.array(shading.GetGlobalAmbient()), p.shape).copy()
for light, l in zip((distant, point), to_lights(p)):
    intensity = light.GetIntensity()
    expected += ka * numpy.array(light.GetAmbientColor()) * intensity
    ndotl = numpy.sum(nu * l, axis=1)
    r = 2.0 * ndotl[:, None] * nu - l
    specular = numpy.maximum(0.0, numpy.sum(r * v, axis=1)) ** alpha
    att = numpy.ones(len(p))
    if light.GetPositional():
        q = numpy.linalg.norm(numpy.array(light.GetPosition()) - p, axis=1)
        a, b, c = light.GetAttenuationValues()
        att = 1.0 / (a + b * q + c * q * q)
    lit = (ndotl > 0.0)[:, None]
    expected += numpy.where(lit, att[:, None] * (kd * numpy.array(light.GetDiffuseColor()) * intensity * ndotl[:, None]
                                                 + ks * numpy.array(light.GetSpecularColor()) * intensity
                                                 * specular[:, None]), 0.0)
err = numpy.abs(color - expected).max()
print("PhongColor against the formula: max %.2g (colours up to %.3f)" % (err, color.max()))
check(err <= 1e-6, "PhongColor = ka G + sum ka La + sum att (kd Ld n.l + ks Ls (r.v)^alpha) within 1e-6 (max %.2g)"
      % err)
check(numpy.count_nonzero(numpy.sum(nu * to_lights(p)[1], axis=1) > 0) > 0.2 * len(p) and
      numpy.ptp(color) > 0.3, "the lit and unlit sides differ (the formula is tested on both)")

finish()
