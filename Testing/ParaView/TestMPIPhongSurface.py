# mpiexec -np N pvbatch TestMPIPhongSurface.py: a sphere distributed by
# ParaView (RedistributeDataSet -> Ghost Cells Generator -> Extract Surface ->
# Surface Normals) shown as a "Phong Surface" with a spot light and a distant
# light, composited over the ranks, equals the one baseline
# ParaView_MPIPhongSurface.png (rendered with -np 1) within the render-test
# thresholds; a 5% tint and flipped normals fail the same comparison.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_testing  # noqa: E402
from li_testing import failures  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
RANKS = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
out_dir = li_testing.OUTPUT_DIR
os.makedirs(out_dir, exist_ok=True)

# The whole sphere in one file piece (read on rank 0), distributed by ParaView.
source = vtkSphereSource()
source.SetThetaResolution(96)
source.SetPhiResolution(96)
source.Update()
mesh = os.path.join(out_dir, "MPIPhongSurface_sphere_np%d.vtp" % RANKS)
writer = vtkXMLPolyDataWriter()
writer.SetFileName(mesh)
writer.SetInputData(source.GetOutput())
writer.Write()
reader = XMLPolyDataReader(FileName=[mesh])
surface = ExtractSurface(Input=GhostCellsGenerator(Input=RedistributeDataSet(Input=reader)))
normals = WeightedSurfaceNormals(Input=surface, Splitting=0)
normals.UpdatePipeline()

view = CreateRenderView()
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.15]
view.UseLight = 0
view.CameraPosition = [0.0, 0.0, 2.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
view.EnableRenderOnInteraction = 0

spot = AddLight(view=view)
spot.Coords = "Scene"
spot.Type = "Positional"
spot.Position = [1.0, 1.0, 1.5]
spot.FocalPoint = [0.0, 0.0, 0.0]
spot.ConeAngle = 10.0
spot.SpotExponent = 4.0
spot.DiffuseColor = [1.0, 0.8, 0.6]
spot.SpecularColor = [0.6, 0.8, 1.0]
spot.Attenuation = [1.0, 0.1, 0.0]
distant = AddLight(view=view)
distant.Coords = "Scene"
distant.Position = [-1.0, 0.5, 1.0]
distant.Intensity = 0.4
distant.AmbientColor = [0.1, 0.1, 0.1]

display = Show(normals, view)
display.ColorArrayName = ["POINTS", ""]
display.Representation = "Phong Surface"
display.DiffuseColor = [0.9, 0.6, 0.3]
display.AmbientColor = [0.9, 0.6, 0.3]
display.Ambient = 0.5
display.Specular = 0.8
display.PhongShininess = 200.0
display.UseGlobalAmbient = 1
display.GlobalAmbient = [0.05, 0.05, 0.1]


actual = li_testing.screenshot(view, "ParaView_MPIPhongSurface.actual.np%d" % RANKS)
print("np %d:" % RANKS, end=" ")
li_testing.compare_with_baseline(actual, "ParaView_MPIPhongSurface")

# Small wrong changes fail the same comparison with the baseline.
print("np %d:" % RANKS)
li_testing.check_wrong_renders_fail("ParaView_MPIPhongSurface", view, normals, display, ".np%d" % RANKS)

# Under MPI neither sys.exit nor os._exit ends pvbatch cleanly (mpiexec reports
# an improper exit), and a live view hangs the exit: delete the view, then end
# normally to pass or raise to fail.
Delete(display)
Delete(view)
del display, view
print("%d checks failed" % len(failures) if failures else "all checks passed")
sys.stdout.flush()
if failures:
    raise RuntimeError("%d checks failed" % len(failures))
