# pvbatch TestEnvironmentTexture.py: images through the plugin's OpenImageIO
# reader and an OpenEXR as a render view's environment.
#  - OpenDataFile on Data/Environments/city.exr picks the OpenImageIO reader
#    and gives 1024x512 image data of 3-component floats; a PNG still opens
#    with ParaView's own reader; a synthetic PNG written by VTK reads back
#    unchanged (the row order against a truth independent of the reader);
#    a missing file is an error with no output.
#  - localillumination.UseEnvironment(exr, view): the view's Background is
#    'Skybox' with an OpenImageIOTexture, the skybox draws the EXR (pixels
#    against the texels along each pixel's ray, li_environment.check_skybox),
#    and the renderer's environment texture is that texture (float, linear);
#    the synthetic PNG as the environment, against the array written (sRGB).
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_environment  # noqa: E402
import li_testing  # noqa: E402
from li_testing import check, finish  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
import localillumination  # noqa: E402  (the plugin's Python module)

os.makedirs(li_testing.OUTPUT_DIR, exist_ok=True)
CITY = os.path.join(li_testing.SOURCE_DIR, "Data", "Environments", "city.exr")

# --- OpenDataFile ------------------------------------------------------------
reader = OpenDataFile(CITY)
check(reader is not None and reader.GetXMLName() == "OpenImageIOReader",
      "OpenDataFile(city.exr) uses the OpenImageIO reader (got %s)" % (reader and reader.GetXMLName()))
reader.UpdatePipeline()
info = reader.GetDataInformation()
check(info.GetDataClassName() == "vtkImageData", "city.exr gives image data (got %s)" % info.GetDataClassName())
check(list(info.GetExtent()) == [0, 1023, 0, 511, 0, 0], "city.exr's extent is 1024 x 512 (got %s)"
      % list(info.GetExtent()))
array = reader.PointData["ImageScalars"]
check(array is not None and array.GetNumberOfComponents() == 3, "ImageScalars has the file's 3 channels")
city = servermanager.Fetch(reader)
scalars = city.GetPointData().GetScalars()
check(scalars.GetDataTypeAsString() == "float", "the fetched scalars are float (got %s)" % scalars.GetDataTypeAsString())
check(city.GetDimensions() == (1024, 512, 1), "the fetched image is 1024 x 512 (got %s)" % (city.GetDimensions(),))
texels = li_environment.image_array(city)

# ParaView's own readers keep their extensions: a PNG opens with the PNG reader.
png = os.path.join(li_testing.SOURCE_DIR, "Data", "Baselines", "ParaView_GuiSmoke.png")
png_reader = OpenDataFile(png)
check(png_reader is not None and png_reader.GetXMLName() != "OpenImageIOReader",
      "a PNG still opens with ParaView's reader (got %s)" % (png_reader and png_reader.GetXMLName()))
Delete(png_reader)

# The row order against an independent truth: a synthetic 8-bit image written
# by VTK's PNG writer (VTK's row 0 becomes the PNG's bottom scanline) reads
# back through the OpenImageIO reader as the same unsigned char array.
import numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGWriter  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402

SYNTHETIC_SIZE = (256, 128)
rows, columns = numpy.mgrid[0:SYNTHETIC_SIZE[1], 0:SYNTHETIC_SIZE[0]]  # rows from the bottom
synthetic = numpy.stack([
    40.0 + 180.0 * columns / (SYNTHETIC_SIZE[0] - 1),  # red grows eastwards
    30.0 + 200.0 * rows / (SYNTHETIC_SIZE[1] - 1),  # green grows upwards: the top is bright
    128.0 + 90.0 * numpy.sin(2.0 * numpy.pi * columns / SYNTHETIC_SIZE[0]) * numpy.cos(numpy.pi * rows / SYNTHETIC_SIZE[1]),
], axis=2).round().astype(numpy.uint8)
image = vtkImageData()
image.SetDimensions(SYNTHETIC_SIZE[0], SYNTHETIC_SIZE[1], 1)
image.GetPointData().SetScalars(numpy_to_vtk(synthetic.reshape(-1, 3).copy()))
SYNTHETIC = os.path.join(li_testing.OUTPUT_DIR, "EnvironmentTexture.synthetic.png")
writer = vtkPNGWriter()
writer.SetFileName(SYNTHETIC)
writer.SetInputData(image)
writer.Write()
synthetic_reader = OpenImageIOImageReader(FileName=SYNTHETIC)
synthetic_reader.UpdatePipeline()
read = servermanager.Fetch(synthetic_reader)
read_scalars = read.GetPointData().GetScalars()
check(read.GetDimensions() == (SYNTHETIC_SIZE[0], SYNTHETIC_SIZE[1], 1) and read_scalars.GetDataTypeAsString()
      == "unsigned char" and read_scalars.GetNumberOfComponents() == 3,
      "the synthetic PNG reads as 256 x 128 unsigned char RGB (got %s, %s)"
      % (read.GetDimensions(), read_scalars.GetDataTypeAsString()))
values = vtk_to_numpy(read_scalars).reshape(SYNTHETIC_SIZE[1], SYNTHETIC_SIZE[0], -1)
check(values.shape == synthetic.shape and numpy.array_equal(values, synthetic),
      "the synthetic PNG reads back unchanged, row 0 at the bottom (%d values differ)"
      % (numpy.count_nonzero(values != synthetic) if values.shape == synthetic.shape else -1))
Delete(synthetic_reader)

# A missing file: an error, no output, no crash.
missing = OpenImageIOImageReader(FileName=os.path.join(li_testing.OUTPUT_DIR, "no-such-environment.exr"))
missing.UpdatePipeline()
check(missing.GetDataInformation().GetNumberOfPoints() == 0, "a missing file gives no points")
Delete(missing)

# --- The view's environment --------------------------------------------------
view = CreateRenderView()
view.ViewSize = li_testing.SCREENSHOT_SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
background = [0.1, 0.1, 0.15]
view.Background = background
texture = localillumination.UseEnvironment(CITY, view)
check(texture.GetXMLName() == "OpenImageIOTexture", "UseEnvironment makes an OpenImageIOTexture")
check(view.BackgroundColorMode == "Skybox", "UseEnvironment sets Background to Skybox")
check(view.BackgroundTexture == texture, "UseEnvironment sets the view's BackgroundTexture")
check(servermanager.ProxyManager().GetProxyName("textures", texture) == "city",
      "the texture is registered with the session's textures as \"city\" (the GUI's texture lists offer it; got %r)"
      % servermanager.ProxyManager().GetProxyName("textures", texture))

Render(view)  # the first render resets the camera: set it afterwards
li_environment.look(view, [1.0, 0.0, 0.0])
li_environment.check_skybox(view, texels, "ParaView_EnvironmentTexture.east", background)
li_environment.look(view, [-0.3, 0.5, -1.0], angle=45.0)
li_environment.check_skybox(view, texels, "ParaView_EnvironmentTexture.up", background)

# The synthetic 8-bit image as the environment: the skybox shows it with
# the texels decoded from sRGB (vtkPVRenderView declares an 8-bit
# environment sRGB; the GPU decodes before filtering), against the array
# written above, not against the reader's output. The image is smooth (at
# most 2.3/255 between neighbouring texels), so the GPU's half-texel precision
# costs at most 1/255 there and every pixel must match the lookup along its
# ray within SMOOTH_MAX_ERROR (measured: max 0.98/255 and 1.0/255, the 8-bit
# framebuffer's rounding being 0.5/255).
SMOOTH_MAX_ERROR = 1.5 / 255.0
synthetic_texture = localillumination.UseEnvironment(SYNTHETIC, view)
linear = synthetic / 255.0
linear = numpy.where(linear <= 0.04045, linear / 12.92, numpy.power((linear + 0.055) / 1.055, 2.4))
li_environment.look(view, [1.0, 0.0, 0.0])
li_environment.check_skybox(view, linear, "ParaView_EnvironmentTexture.synthetic.east", background, SMOOTH_MAX_ERROR)
li_environment.look(view, [0.2, 0.8, -0.4], angle=45.0)
li_environment.check_skybox(view, linear, "ParaView_EnvironmentTexture.synthetic.up", background, SMOOTH_MAX_ERROR)
check(synthetic_texture.GetClientSideObject().GetUseSRGBColorSpace(), "an 8-bit environment is declared sRGB")
view.BackgroundTexture = texture
Render(view)

renderer = view.GetClientSideObject().GetRenderer()
environment = renderer.GetEnvironmentTexture()
check(environment is not None and environment == texture.GetClientSideObject(),
      "the renderer's environment texture is the OpenImageIOTexture's vtkTexture")
if environment is not None:
    data = environment.GetInput()
    check(data is not None and data.GetDimensions() == (1024, 512, 1)
          and data.GetPointData().GetScalars().GetDataTypeAsString() == "float",
          "the environment texture's image is the EXR's 1024 x 512 floats")
    check(not environment.GetUseSRGBColorSpace(), "a float environment is declared linear (not sRGB)")
    source = environment.GetInputAlgorithm()
    check(source is not None and source.GetClassName() == "vtkOpenImageIONetworkSource",
          "the texture's image comes from vtkOpenImageIONetworkSource (got %s)" % (source and source.GetClassName()))

# Background back to a single colour: the renderer's environment is no longer the texture.
view.BackgroundColorMode = "Single Color"
Render(view)
check(renderer.GetEnvironmentTexture() != texture.GetClientSideObject(),
      "with a single-colour background the EXR is no longer the environment")

# A missing file through UseEnvironment: an error (ValueError), nothing changed.
try:
    localillumination.UseEnvironment(os.path.join(li_testing.OUTPUT_DIR, "no-such-environment.exr"), view)
    check(False, "UseEnvironment on a missing file raises")
except ValueError as error:
    print("UseEnvironment on a missing file:", error)
    check("no-such-environment.exr" in str(error), "the error names the file")
check(view.BackgroundColorMode == "Single Color", "a failed UseEnvironment leaves the view as it was")

Delete(view)
del view
finish()
