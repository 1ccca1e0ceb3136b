# mpiexec -np N pvbatch TestMPISurfaceNormals.py: Surface Normals on a mesh
# that ParaView distributes (RedistributeDataSet -> Ghost Cells Generator ->
# Extract Surface -> Surface Normals) equal, at every non-ghost point, the
# serial result within 1e-5 degrees, on a 96x96 sphere and the Stanford bunny.
# ParaView's own Generate Surface Normals on the same pipelines is printed
# beside ours (reported, not asserted), and the pipeline without Ghost Cells
# Generator is printed too: RedistributeDataSet and Extract Surface do not
# provide the ghost level Surface Normals requests, so the seam points are
# wrong there.
#
# The serial result comes from the same run: the mesh is written to a .vtp
# file with one piece, which ParaView's XML reader hands to rank 0 alone, so
# "reader -> Surface Normals" is the serial computation; points are matched by
# their exact float coordinates, which redistribution keeps.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from li_testing import OUTPUT_DIR, SOURCE_DIR, check, failures  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
from vtkmodules.vtkIOLegacy import vtkPolyDataReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
RANKS = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
TOLERANCE = 1e-5  # degrees


def write_single_piece(polydata, name):
    os.makedirs(OUTPUT_DIR, exist_ok=True)
    path = os.path.join(OUTPUT_DIR, "MPISurfaceNormals_%s_np%d.vtp" % (name, RANKS))
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    writer.Write()
    return path


def fetch(proxy):
    """(points, normals, point ghost flags, number of ghost cells) gathered to rank 0."""
    proxy.UpdatePipeline()  # Fetch picks its append filter from the data information
    data = dsa.WrapDataObject(servermanager.Fetch(proxy))
    points = numpy.array(data.Points, dtype=numpy.float64)
    normals = numpy.array(data.PointData["Normals"], dtype=numpy.float64)
    ghosts = data.PointData["vtkGhostType"]
    ghosts = numpy.zeros(len(points)) if isinstance(ghosts, dsa.VTKNoneArray) else numpy.array(ghosts)
    cell_ghosts = data.CellData["vtkGhostType"]
    ghost_cells = 0 if isinstance(cell_ghosts, dsa.VTKNoneArray) else int(numpy.count_nonzero(cell_ghosts))
    return points, normals, ghosts, ghost_cells


def deviation(serial, distributed):
    """(max degrees, points over TOLERANCE, non-ghost points, unmatched points, ghost cells)."""
    reference = {tuple(p): n for p, n in zip(serial[0], serial[1])}
    points, normals, ghosts, ghost_cells = distributed
    worst, over, count, unmatched = 0.0, 0, 0, 0
    for p, n, g in zip(points, normals, ghosts):
        if g != 0:
            continue
        r = reference.get(tuple(p))
        if r is None:
            unmatched += 1
            continue
        angle = numpy.degrees(numpy.arctan2(numpy.linalg.norm(numpy.cross(n, r)), numpy.dot(n, r)))
        worst = max(worst, angle)
        over += angle > TOLERANCE
        count += 1
    return worst, over, count, unmatched, ghost_cells


sphere = vtkSphereSource()
sphere.SetThetaResolution(96)
sphere.SetPhiResolution(96)
sphere.Update()
bunny = vtkPolyDataReader()
bunny.SetFileName(os.path.join(SOURCE_DIR, "Data", "Meshes", "bunny.vtk"))
bunny.Update()
check(bunny.GetOutput().GetNumberOfPoints() == 1839, "the bunny has 1839 points")

for name, mesh in (("sphere96x96", sphere.GetOutput()), ("bunny", bunny.GetOutput())):
    reader = XMLPolyDataReader(FileName=[write_single_piece(mesh, name)])
    redistributed = RedistributeDataSet(Input=reader)
    with_ghosts = ExtractSurface(Input=GhostCellsGenerator(Input=redistributed))
    without_ghosts = ExtractSurface(Input=redistributed)
    for label, make in (("Surface Normals", SurfaceNormals), ("Generate Surface Normals", GenerateSurfaceNormals)):
        serial = fetch(make(Input=reader, Splitting=0))
        check(len(serial[0]) == mesh.GetNumberOfPoints(), "%s %s: the serial output has the mesh's %d points"
              % (name, label, mesh.GetNumberOfPoints()))
        for pipeline, source in (("RedistributeDataSet+GhostCellsGenerator+ExtractSurface", with_ghosts),
                                 ("RedistributeDataSet+ExtractSurface (no ghosts)", without_ghosts)):
            worst, over, count, unmatched, ghost_cells = deviation(serial, fetch(make(Input=source, Splitting=0)))
            print("np %d %s %s via %s: max %.3g degrees from serial, %d of %d non-ghost points over %g, "
                  "%d unmatched, %d ghost cells"
                  % (RANKS, name, label, pipeline, worst, over, count, TOLERANCE, unmatched, ghost_cells))
            if label == "Surface Normals" and source is with_ghosts:
                check(unmatched == 0, "%s: every distributed point has a serial twin" % name)
                check(count == mesh.GetNumberOfPoints(), "%s: %d non-ghost points (each mesh point once), got %d"
                      % (name, mesh.GetNumberOfPoints(), count))
                check(worst <= TOLERANCE, "%s: Surface Normals within %g degrees of serial (got %.3g at %d points)"
                      % (name, TOLERANCE, worst, over))
                check(RANKS == 1 or ghost_cells > 0, "%s: the partitions have ghost cells on %d ranks" % (name, RANKS))

# Under MPI neither sys.exit nor os._exit ends pvbatch cleanly (mpiexec reports
# an improper exit): with no view alive, end normally to pass, raise to fail.
print("%d checks failed" % len(failures) if failures else "all checks passed")
sys.stdout.flush()
if failures:
    raise RuntimeError("%d checks failed" % len(failures))
