# mpiexec -np N pvbatch TestMPISurfaceNormals.py: Surface Normals on a mesh
# that ParaView distributes (RedistributeDataSet -> Ghost Cells Generator ->
# Extract Surface -> Surface Normals) equal, at every non-ghost point, the
# serial result within 1e-5 degrees, on a 96x96 sphere and the Stanford bunny
# (CGAL's bunny00, Data/Meshes/bunny00.vtp);
# Reflection Vectors, Phong Shading (CPU) and Implicit Normals equal their
# serial results at every point.
# ParaView's own Generate Surface Normals on the same pipelines is printed
# beside ours (reported, not asserted), and the pipeline without Ghost Cells
# Generator is printed too: RedistributeDataSet and Extract Surface do not
# provide the ghost level the filters request, so Generate Surface Normals is
# wrong at the seam points there, and Surface Normals exchanges the seams
# itself (asserted in TestMPISurfaceNormalsSeams.py).
#
# The serial result comes from the same run: the mesh is written to a .vtp
# file with one piece, which ParaView's XML reader hands to rank 0 alone, so
# "reader -> Surface Normals" is the serial computation; points are matched by
# their exact float coordinates, which redistribution keeps.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_testing  # noqa: E402
from li_testing import SOURCE_DIR, check, failures  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
RANKS = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
TOLERANCE = 1e-5  # degrees


def write_single_piece(polydata, name):
    return li_testing.write_single_piece(polydata, "MPISurfaceNormals_%s_np%d" % (name, RANKS))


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
bunny = vtkXMLPolyDataReader()
bunny.SetFileName(os.path.join(SOURCE_DIR, "Data", "Meshes", "bunny00.vtp"))
bunny.Update()
check(bunny.GetOutput().GetNumberOfPoints() == 37706, "the bunny has 37706 points")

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

# The other filters are pointwise: on the distributed sphere they must equal
# the serial result at every non-ghost point.
def fetch_array(proxy, array):
    """{point coordinates: value} of a point array, non-ghost points only, gathered to rank 0."""
    proxy.UpdatePipeline()
    data = dsa.WrapDataObject(servermanager.Fetch(proxy))
    found = data.PointData[array]
    if isinstance(found, dsa.VTKNoneArray):
        check(False, "%s: no point array %s (arrays: %s)" % (proxy.GetXMLLabel(), array, data.PointData.keys()))
        return {}
    ghosts = data.PointData["vtkGhostType"]
    ghosts = numpy.zeros(data.GetNumberOfPoints()) if isinstance(ghosts, dsa.VTKNoneArray) else numpy.array(ghosts)
    values = numpy.array(found, dtype=numpy.float64).reshape(data.GetNumberOfPoints(), -1)
    points = numpy.array(data.Points, dtype=numpy.float64)
    return {tuple(p): v for p, v, g in zip(points, values, ghosts) if g == 0}


view, distant, spot = li_testing.two_light_view()
reader = XMLPolyDataReader(FileName=[write_single_piece(sphere.GetOutput(), "sphere96x96")])
serialNormals = WeightedSurfaceNormals(Input=reader, Splitting=0)
distributedNormals = WeightedSurfaceNormals(
    Input=ExtractSurface(Input=GhostCellsGenerator(Input=RedistributeDataSet(Input=reader))), Splitting=0)
for label, make, arrays in (
        ("Reflection Vectors", lambda i: ReflectionVectors(Input=i, Lights=[distant, spot], EyePosition=[0, 0, 5]),
         ("Reflection_0", "NdotL_1", "RdotV_1")),
        ("Phong Shading (CPU)", lambda i: PhongShadingCPU(Input=i, Lights=[distant, spot], EyePosition=[0, 0, 5],
                                                          Specular=0.5), ("PhongColor",)),
        ("Implicit Normals", lambda i: ImplicitNormals(Input=i, ImplicitFunction="Sphere"), ("Normals",))):
    serialFilter, distributedFilter = make(serialNormals), make(distributedNormals)
    for array in arrays:
        serial, distributed = fetch_array(serialFilter, array), fetch_array(distributedFilter, array)
        worst = max((float(numpy.abs(v - serial[p]).max()) for p, v in distributed.items() if p in serial),
                    default=float("inf"))
        print("np %d %s %s: %d points, max difference from serial %.3g" % (RANKS, label, array, len(distributed),
                                                                            worst))
        check(len(distributed) == len(serial) and all(p in serial for p in distributed),
              "%s %s: every point once, matched to the serial result" % (label, array))
        check(worst <= 1e-6, "%s %s: equal to the serial result (max difference %.3g)" % (label, array, worst))
del view

# Under MPI neither sys.exit nor os._exit ends pvbatch cleanly (mpiexec reports
# an improper exit): with no view alive, end normally to pass, raise to fail.
print("%d checks failed" % len(failures) if failures else "all checks passed")
sys.stdout.flush()
if failures:
    raise RuntimeError("%d checks failed" % len(failures))
