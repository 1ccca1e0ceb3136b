# pvbatch Scripts/demo.py OUTPUT.png  (run by Scripts/demo.sh)
#
# The Stanford bunny (CGAL's bunny00, 75,408 triangles, Data/Meshes/bunny00.vtp)
# through the plugin: Weighted Surface Normals, Reflection Vectors (arrows for one
# light) and a Phong Surface lit by global ambient, a point light with
# attenuation, a spot light and a distant light; then the same Phong Surface
# with a mirror-reflection term in an HDR environment (Data/Environments/
# city.exr, read through OpenImageIO) shown as the view's skybox. Writes
# OUTPUT.png and OUTPUT-compare.png (ParaView's default lighting of the same
# lights, the Phong Surface, and the reflecting Phong Surface, each panel
# labelled).
import os
import sys

import paraview.simple
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkFiltersCore import vtkImageAppend

here = os.path.dirname(os.path.abspath(__file__))
output = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "demo.png")
LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
paraview.simple._DisableFirstRenderCameraReset()  # keep the camera set below
import localillumination  # noqa: E402  (the plugin's Python module)

# The mesh is y up, facing -x, about one unit across and centred on the origin.
bunny = XMLPolyDataReader(FileName=[os.path.join(here, "..", "Data", "Meshes", "bunny00.vtp")])
normals = WeightedSurfaceNormals(Input=bunny)  # Max weighting, splitting at 30 degrees
normals.UpdatePipeline()

view = CreateRenderView()
view.ViewSize = [800, 700]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.05, 0.05, 0.08]
view.UseLight = 0  # no light kit: only the lights below

# The lecture's four light types.
point = AddLight(view=view)
point.Coords = "Scene"
point.Type = "Positional"
point.ConeAngle = 180.0  # >= 90: a point light
point.Position = [-0.6, 0.12, 0.8]
point.DiffuseColor = [1.0, 0.85, 0.6]
point.SpecularColor = [1.0, 1.0, 1.0]
point.Attenuation = [0.3, 0.5, 0.3]
spot = AddLight(view=view)
spot.Coords = "Scene"
spot.Type = "Positional"
spot.Position = [0.6, 0.32, 0.4]
spot.FocalPoint = [0.0, -0.38, 0.0]
spot.ConeAngle = 18.0
spot.SpotExponent = 6.0
spot.DiffuseColor = [0.45, 0.6, 1.0]
spot.SpecularColor = [0.8, 0.9, 1.0]
distant = AddLight(view=view)
distant.Coords = "Scene"
distant.Type = "Directional"
distant.Position = [0.0, 2.0, -1.0]
distant.FocalPoint = [0.0, 0.0, 0.0]
distant.Intensity = 0.35
distant.DiffuseColor = [1.0, 1.0, 1.0]
distant.SpecularColor = [0.0, 0.0, 0.0]
fill = AddLight(view=view)  # ambient-only: black diffuse and specular
fill.Coords = "Scene"
fill.DiffuseColor = [0.0, 0.0, 0.0]
fill.SpecularColor = [0.0, 0.0, 0.0]
fill.AmbientColor = [0.1, 0.1, 0.2]

surface = Show(normals, view)
surface.ColorArrayName = ["POINTS", ""]
surface.DiffuseColor = [0.85, 0.72, 0.55]
surface.AmbientColor = [0.85, 0.72, 0.55]
surface.Ambient = 0.6
surface.Diffuse = 0.9
surface.Specular = 0.5
surface.SpecularPower = 40.0

# Reflection vectors of the spot light, as arrows on a subset of points.
reflection = ReflectionVectors(Input=normals, Lights=[spot])
reflection.ComputeRdotV = 0
arrows = Glyph(Input=reflection, GlyphType="Arrow")
arrows.OrientationArray = ["POINTS", "Reflection_0"]
arrows.ScaleArray = ["POINTS", "No scale array"]
arrows.ScaleFactor = 0.06
arrows.GlyphMode = "Every Nth Point"
arrows.Stride = 401
arrowDisplay = Show(arrows, view)
arrowDisplay.ColorArrayName = ["POINTS", ""]
arrowDisplay.DiffuseColor = [0.3, 0.8, 1.0]

view.CameraPosition = [0.3, 0.2, 1.5]  # the direction; ResetCamera sets the distance
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
view.ResetCamera(False)
GetActiveCamera().Dolly(1.2)
localillumination.UseViewLighting(reflection, view)  # the view's camera as the eye
reflection.Lights = [spot]  # arrows for the spot light only


# Each panel names its lighting in the screenshot.
label = Text(Text="")
labelDisplay = Show(label, view)
labelDisplay.WindowLocation = "Upper Center"
labelDisplay.FontSize = 26
labelDisplay.Color = [0.92, 0.92, 0.92]
caption = Text(Text="")
captionDisplay = Show(caption, view)
captionDisplay.WindowLocation = "Lower Center"
captionDisplay.FontSize = 17
captionDisplay.Color = [0.7, 0.7, 0.7]


def save(path, text, note):
    label.Text = text
    caption.Text = note
    Render(view)
    SaveScreenshot(path, view, ImageResolution=view.ViewSize)


# ParaView's default lighting of the same lights (one colour per light, no
# ambient colours, no global ambient), then the Phong Surface.
stock = output[:-4] + "-stock.png"
surface.Representation = "Surface"
save(stock, "ParaView Surface (VTK lighting)",
     "one colour per light, no ambient-only light, no global ambient")
surface.Representation = "Phong Surface"
surface.UseGlobalAmbient = 1
surface.GlobalAmbient = [0.08, 0.08, 0.08]
surface.PhongShininess = 60.0
save(output, "Phong Surface (this plugin)",
     "ambient, diffuse and specular colour per light, ambient-only light, global ambient")

# The lecture's "need other techniques": the environment reflected along the
# view reflection, I = Phong + kr E(r_v), with the environment as the skybox.
mirror = output[:-4] + "-mirror.png"
localillumination.UseEnvironment(os.path.join(here, "..", "Data", "Environments", "city.exr"), view)
surface.Reflectivity = [0.15, 0.15, 0.15]  # the environment is HDR: its sky is brighter than 1
labelDisplay.Color = [0.05, 0.05, 0.05]  # on the bright skybox
captionDisplay.Color = [0.05, 0.05, 0.05]
save(mirror, "Phong Surface + mirror reflection",
     "kr = 0.15: the city environment (the skybox) seen along the view reflection")

append = vtkImageAppend()
for path in (stock, output, mirror):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    append.AddInputData(reader.GetOutput())
append.SetAppendAxis(0)
writer = vtkPNGWriter()
writer.SetFileName(output[:-4] + "-compare.png")
writer.SetInputConnection(append.GetOutputPort())
writer.Write()
os.remove(stock)
os.remove(mirror)
# Straight to the process's stdout: ParaView 5.13's pvbatch hands Python's
# stdout to VTK's output window, whose buffer os._exit would drop.
os.write(1, ("wrote %s\nwrote %s (left: ParaView's default lighting, middle: Phong Surface, right: with "
             "mirror reflection)\n" % (output, output[:-4] + "-compare.png")).encode())
del view
os._exit(0)
