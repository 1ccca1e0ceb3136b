# pvpython TestPythonPipeline.py: a plain VTK pipeline through the wrapped
# classes (vtkSphereSource -> vtkSurfaceNormals -> vtkPhongMapper in a
# vtkRenderWindow, offscreen, the lights as vtkLights) renders the image that
# the same scene gives from C++ (PythonSceneReference.cxx, whose path is in
# LOCALILLUMINATION_PYTHON_SCENE_REFERENCE), within 1/255 at every pixel.
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from li_testing import OUTPUT_DIR, check, finish, read_png  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import LoadPlugin  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGWriter  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderWindow, vtkRenderer,  # noqa: E402
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401  (the OpenGL render window)

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False)
from localillumination import vtkPhongMapper, vtkSurfaceNormals  # noqa: E402

os.makedirs(OUTPUT_DIR, exist_ok=True)
reference_png = os.path.join(OUTPUT_DIR, "PythonPipeline.cxx.png")
python_png = os.path.join(OUTPUT_DIR, "PythonPipeline.py.png")
wrong_png = os.path.join(OUTPUT_DIR, "PythonPipeline.wrong.py.png")

# The scene of PythonSceneReference.cxx, line by line.
sphere = vtkSphereSource()
sphere.SetRadius(1.0)
sphere.SetThetaResolution(64)
sphere.SetPhiResolution(32)
normals = vtkSurfaceNormals()
normals.SetInputConnection(sphere.GetOutputPort())
normals.SetSplitting(False)
mapper = vtkPhongMapper()
mapper.SetInputConnection(normals.GetOutputPort())
mapper.GetSettings().SetShininess(60.0)
mapper.GetSettings().SetSpecularModelToPhong()

actor = vtkActor()
actor.SetMapper(mapper)
prop = actor.GetProperty()
prop.SetColor(0.8, 0.5, 0.3)
prop.SetAmbient(0.1)
prop.SetDiffuse(0.7)
prop.SetSpecular(0.5)
prop.SetSpecularColor(1.0, 1.0, 1.0)

distant = vtkLight()
distant.SetLightTypeToSceneLight()
distant.SetPositional(False)
distant.SetPosition(1.0, 1.0, 1.0)
distant.SetFocalPoint(0.0, 0.0, 0.0)
distant.SetIntensity(0.8)
point = vtkLight()
point.SetLightTypeToSceneLight()
point.SetPositional(True)
point.SetConeAngle(180.0)
point.SetPosition(-2.0, 1.0, 3.0)
point.SetColor(0.3, 0.6, 1.0)
point.SetAttenuationValues(1.0, 0.05, 0.0)

renderer = vtkRenderer()
renderer.SetBackground(0.1, 0.1, 0.2)
renderer.AutomaticLightCreationOff()
renderer.AddLight(distant)
renderer.AddLight(point)
renderer.AddActor(actor)
camera = renderer.GetActiveCamera()
camera.SetPosition(0.0, 0.0, 5.0)
camera.SetFocalPoint(0.0, 0.0, 0.0)
camera.SetViewUp(0.0, 1.0, 0.0)
camera.SetViewAngle(30.0)
renderer.ResetCameraClippingRange()

window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetSize(300, 300)
window.AddRenderer(renderer)


def render_to(path):
    window.Render()
    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.SetInputBufferTypeToRGB()
    capture.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(capture.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()
    return read_png(path)


image = render_to(python_png)
signature = mapper.GetShaderSignature()
print("Python: shader", signature, "rebuilds", mapper.GetShaderRebuildCount())
check("distant=1" in signature and "point=1" in signature,
      "the Phong mapper's shader is specialized for one distant and one point light (got %r)" % signature)

run = subprocess.run([os.environ["LOCALILLUMINATION_PYTHON_SCENE_REFERENCE"], reference_png],
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
print("C++:", run.stdout.strip())
if check(run.returncode == 0, "the C++ reference rendered (exit %d)" % run.returncode):
    reference = read_png(reference_png)
    check(image.shape == reference.shape, "same size: %s vs %s" % (image.shape, reference.shape))
    if image.shape == reference.shape:
        diff = numpy.abs(image - reference).max()
        print("Python against C++: max difference %.1f/255" % (diff * 255))
        check(diff <= 1.0 / 255.0 + 1e-9, "Python render equals C++ within 1/255 (max %.1f/255)" % (diff * 255))
        # The comparison can fail: the sphere is drawn and lit (not background
        # everywhere), and a shininess of 20 instead of 60 is far from it.
        lit = numpy.count_nonzero(numpy.abs(image - numpy.array([0.1, 0.1, 0.2])).max(axis=2) > 0.05)
        check(lit > 0.2 * image.shape[0] * image.shape[1], "the sphere covers the image (%d lit pixels)" % lit)
        mapper.GetSettings().SetShininess(20.0)
        wrong = numpy.abs(render_to(wrong_png) - reference).max()
        print("shininess 20 against C++: max difference %.1f/255" % (wrong * 255))
        check(wrong > 1.0 / 255.0, "a different shininess fails the comparison (max %.1f/255)" % (wrong * 255))

finish()
