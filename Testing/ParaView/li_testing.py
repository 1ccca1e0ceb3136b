"""Helpers for the pvbatch tests: checks that count failures, and the image
comparison of Testing/Support/ImageCompare.h (same thresholds, same
LI_REGENERATE_BASELINES switch) for screenshots saved by ParaView."""
import os
import sys

import numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

SOURCE_DIR = os.environ["LOCALILLUMINATION_SOURCE_DIR"]
OUTPUT_DIR = os.environ.get("LOCALILLUMINATION_OUTPUT_DIR", os.getcwd())
FAIL_DIFFERENCE = 2.0 / 255.0
MAX_FAILING_FRACTION = 0.0005
MAX_MEAN_ERROR = 0.25 / 255.0
SCREENSHOT_SIZE = [300, 300]  # every suite's view and baseline

failures = []


def check(condition, message):
    """Records a failed check (and prints it) without stopping the test."""
    if not condition:
        failures.append(message)
        print("FAIL:", message)
    return condition


def write_single_piece(polydata, stem):
    """Writes polydata to OUTPUT_DIR/<stem>.vtp in one piece (ParaView's XML
    reader hands it to rank 0 alone: the serial run of an MPI test); returns
    the path."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    os.makedirs(OUTPUT_DIR, exist_ok=True)
    path = os.path.join(OUTPUT_DIR, stem + ".vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    writer.Write()
    return path


def two_light_view():
    """(view, distant, spot): a render view with the MPI tests' two added lights."""
    from paraview import simple

    view = simple.CreateRenderView()
    distant = simple.AddLight(view=view)
    distant.Position = [1.0, 1.0, 2.0]
    spot = simple.AddLight(view=view)
    spot.Type = "Positional"
    spot.Position = [0.0, 2.0, 2.0]
    spot.ConeAngle = 40.0
    spot.Attenuation = [1.0, 0.2, 0.0]
    return view, distant, spot


def flush():
    """Flushes what the script printed, before an os._exit. ParaView 5.13's
    pvbatch and pvpython hand Python's output (sys.stdout is a
    vtkPythonStdStreamCaptureHelper) to VTK's output window, which writes it
    into the C library's stdout; os._exit does not flush that buffer, so
    under CTest (stdout a pipe) all of it was lost. 5.11 writes through."""
    import ctypes

    sys.stdout.flush()
    sys.stderr.flush()
    ctypes.CDLL(None).fflush(None)


def finish():
    """Ends pvbatch with the test's status (os._exit: pvbatch crashes on sys.exit with live views)."""
    print("%d checks failed" % len(failures) if failures else "all checks passed")
    flush()
    os._exit(1 if failures else 0)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)[:, :, :3].astype(numpy.float64) / 255.0


def compare_images(actual, baseline):
    """(passed, message) with the thresholds of ImageCompare.h."""
    if actual.shape != baseline.shape:
        return False, "size mismatch: %s vs %s" % (actual.shape, baseline.shape)
    diff = numpy.abs(actual - baseline)
    failing = int(numpy.count_nonzero(diff.max(axis=2) > FAIL_DIFFERENCE))
    total = actual.shape[0] * actual.shape[1]
    mean = float(diff.mean())
    passed = failing <= MAX_FAILING_FRACTION * total and mean <= MAX_MEAN_ERROR
    return passed, "%s: %d of %d pixels differ by more than 2/255, mean error %.3f/255, max %.0f/255" % (
        "match" if passed else "MISMATCH", failing, total, mean * 255, diff.max() * 255)


def baseline_path(name):
    return os.path.join(SOURCE_DIR, "Data", "Baselines", name + ".png")


def screenshot(view, stem):
    """Renders view and saves it (SCREENSHOT_SIZE) as OUTPUT_DIR/<stem>.png; returns the path."""
    from paraview import simple

    path = os.path.join(OUTPUT_DIR, stem + ".png")
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=SCREENSHOT_SIZE)
    return path


def check_wrong_renders_fail(name, view, normals, display, suffix=""):
    """The check of every render suite (README, Tests): a 5% tint (the display's
    diffuse and ambient colour 5% less red) and flipped normals (the normals
    reversed, the polygons not: FlipNormals would reverse both, which two-sided
    lighting renders the same) each fail the comparison with the committed
    baseline Data/Baselines/<name>.png. display shows normals (a Surface
    Normals output) as a Phong Surface in view; the wrong renders are saved as
    <name>.tint<suffix>.png and <name>.flipped<suffix>.png. Restores the
    display's colours and visibility afterwards."""
    from paraview import simple

    path = baseline_path(name)
    if not check(os.path.exists(path), "missing baseline %s: the wrong renders have nothing to fail" % path):
        return
    baseline = read_png(path)

    def fails(kind, what):
        passed, message = compare_images(read_png(screenshot(view, name + "." + kind + suffix)), baseline)
        print("%s: %s against %s" % (what, message, path))
        check(not passed, "%s passes the comparison with the baseline %s" % (what, path))

    colors = {key: list(getattr(display, key)) for key in ("DiffuseColor", "AmbientColor")}
    for key, color in colors.items():
        setattr(display, key, [0.95 * color[0]] + color[1:])
    fails("tint", "a 5% tint (5% less red)")
    for key, color in colors.items():
        setattr(display, key, color)

    flipped = simple.Calculator(Input=normals, ResultArrayName="Normals", Function="-Normals", ResultNormals=1)
    simple.Hide(normals, view)
    flipped_display = simple.Show(flipped, view)
    flipped_display.ColorArrayName = ["POINTS", ""]
    flipped_display.Representation = "Phong Surface"
    for key in ("DiffuseColor", "AmbientColor", "SpecularColor", "Ambient", "Diffuse", "Specular",
                "SpecularPower", "PhongShininess", "SpecularModel", "PhongInterpolation", "ClampColor",
                "UseGlobalAmbient", "GlobalAmbient", "ShaderSpecialization"):
        setattr(flipped_display, key, getattr(display, key))
    fails("flipped", "flipped normals")
    simple.Hide(flipped, view)
    simple.Delete(flipped)
    simple.Show(normals, view)


def compare_with_baseline(actual_png, name):
    """Compares a saved screenshot with Data/Baselines/<name>.png."""
    path = baseline_path(name)
    if os.environ.get("LI_REGENERATE_BASELINES", "0") not in ("", "0"):
        import shutil
        shutil.copyfile(actual_png, path)
        print("baseline regenerated:", path)
        return True
    if not os.path.exists(path):
        return check(False, "missing baseline %s (the rendered image is %s); inspect it and rerun with "
                     "LI_REGENERATE_BASELINES=1" % (path, actual_png))
    passed, message = compare_images(read_png(actual_png), read_png(path))
    print(name, message)
    return check(passed, "%s: %s (actual %s)" % (name, message, actual_png))
