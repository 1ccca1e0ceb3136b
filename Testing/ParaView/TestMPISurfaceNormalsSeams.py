# mpiexec -np N pvbatch TestMPISurfaceNormalsSeams.py: Surface Normals on a
# mesh that ParaView distributes WITHOUT a Ghost Cells Generator
# (reader -> RedistributeDataSet -> Extract Surface -> Surface Normals) equals
# the serial result within 1e-5 degrees at every point of every piece: the
# filter exchanges the polygons around the seam points itself (SeamExchange).
# - a 96x96 sphere, Splitting off;
# - CGAL's fandisk (a CAD part, sharp edges crossing the seams) and a
#   tessellated box with bulged faces, Splitting on: the same set of output points (position
#   and normal) as serial, both ways;
# - Consistency: a sphere whose polygons with x > 0 were reversed in the file:
#   the serial answer (every piece takes the orientation of global cell 0);
# - Reflection Vectors and Phong Shading (CPU) on that pipeline equal serial;
# - with a Ghost Cells Generator the filter uses the ghost cells and exchanges
#   nothing (0 bytes, no exchange counted on the first process);
# - Wavelet -> Contour (an image source supplies the ghost level the filter
#   asks for) equals the serial contour's normals, and its Phong Surface
#   composited over the ranks equals the serial image within 1/255 when the
#   ranks upload the serial run's vertex floats (Coordinate Shift Scale Method
#   Disable), and differs from it no more than ParaView's Surface does with
#   ParaView's default per-piece vertex mapping;
# - ParaView's Sphere and Cylinder sources straight into Surface Normals (each
#   rank makes its own piece: the Sphere's pieces compute their seam meridian
#   anew, so their copies of a point differ in the last bits, sin(2 pi) != 0)
#   equal a serial run of the same source, points matched by position within
#   1e-6; with Seam Tolerance 0 (exact coordinates) the Sphere is off by more
#   than 0.1 degrees and warns;
# - CGAL's fandisk redistributed with every other rank's coordinates moved
#   by one unit in the last place equals serial (and with Seam Tolerance 0
#   does not);
# - pieces whose boundary points match no other piece's (moved by 1e-4 per
#   rank) give one warning that states the count and what to add, and so do
#   pieces of which only part of the seam is moved (the rest matches).
# The serial result comes from the same run: a mesh written to a .vtp file
# with one piece is read by rank 0 alone, so "reader -> Surface Normals" is
# the serial computation; points are matched by their exact coordinates
# (within 1e-6 for the sources' own pieces and the moved ones).
import builtins
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_testing  # noqa: E402
from li_testing import check, failures  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
from vtkmodules.util.misc import calldata_type  # noqa: E402
from vtkmodules.util.vtkConstants import VTK_STRING  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkContourFilter  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkCylinderSource, vtkSphereSource, vtkTessellatedBoxSource  # noqa: E402
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource  # noqa: E402

LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False, ns=globals())
RANKS = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
TOLERANCE = 1e-5  # degrees
REAL_MESHES = os.environ.get("LOCALILLUMINATION_REAL_MESHES", "")


def write_single_piece(polydata, name):
    return li_testing.write_single_piece(polydata, "MPISurfaceNormalsSeams_%s_np%d" % (name, RANKS))


def read_off(path):
    """A vtkPolyData of an OFF file (CGAL's meshes)."""
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    check(words[0] == "OFF", "%s is an OFF file" % path)
    nv, nf = int(words[1]), int(words[2])
    at = 4
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for i in range(nv):
        points.InsertNextPoint(float(words[at]), float(words[at + 1]), float(words[at + 2]))
        at += 3
    polys = vtkCellArray()
    for i in range(nf):
        n = int(words[at])
        polys.InsertNextCell(n, [int(w) for w in words[at + 1:at + 1 + n]])
        at += 1 + n
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    return mesh


def fetch(proxy):
    """(points, normals, point ghost flags) gathered to rank 0."""
    proxy.UpdatePipeline()  # Fetch picks its append filter from the data information
    data = dsa.WrapDataObject(servermanager.Fetch(proxy))
    points = numpy.array(data.Points, dtype=numpy.float64).reshape(-1, 3)
    normals = numpy.array(data.PointData["Normals"], dtype=numpy.float64).reshape(-1, 3)
    ghosts = data.PointData["vtkGhostType"]
    ghosts = numpy.zeros(len(points)) if isinstance(ghosts, dsa.VTKNoneArray) else numpy.array(ghosts)
    return points, normals, ghosts


def degrees_between(a, b):
    return float(numpy.degrees(numpy.arctan2(numpy.linalg.norm(numpy.cross(a, b)), numpy.dot(a, b))))


def by_position(points, normals, ghosts=None):
    table = {}
    for i, (p, n) in enumerate(zip(points, normals)):
        if ghosts is None or ghosts[i] == 0:
            table.setdefault(tuple(p), []).append(n)
    return table


# The helpers below call builtins.min/max/abs (and avoid names such as `angle`): in
# pvbatch a Programmable Filter's
# script runs in this module, and its preamble imports numpy's and numpy_interface's names here.
def near_table(table, distance):
    """lookup(p): the normals of table's positions within `distance` of p (a grid of that cell)."""
    if distance == 0.0:
        return lambda p: table.get(p, [])
    cells = {}
    for p, normals in table.items():
        cells.setdefault(tuple(int(numpy.floor(c / distance)) for c in p), []).append((p, normals))

    def lookup(p):
        key = [int(numpy.floor(c / distance)) for c in p]
        found = []
        for i in (-1, 0, 1):
            for j in (-1, 0, 1):
                for k in (-1, 0, 1):
                    for q, normals in cells.get((key[0] + i, key[1] + j, key[2] + k), []):
                        if builtins.max(builtins.abs(a - b) for a, b in zip(p, q)) <= distance:
                            found.extend(normals)
        return found
    return lookup


def compare(serial, distributed, distance=0.0):
    """(max degrees distributed -> serial, max degrees serial -> distributed, points off, unmatched
    positions either way): each non-ghost distributed point against the closest serial normal at
    its position, and each serial point against the closest distributed normal at its position
    (positions equal, or within `distance` in every coordinate)."""
    s = by_position(serial[0], serial[1])
    d = by_position(*distributed)
    in_s, in_d = near_table(s, distance), near_table(d, distance)
    worst, back, off, unmatched = 0.0, 0.0, 0, 0
    for p, normals in d.items():
        there = in_s(p)
        if not there:
            unmatched += len(normals)
            continue
        for n in normals:
            a = builtins.min(degrees_between(n, r) for r in there)
            worst = builtins.max(worst, a)
            off += a > TOLERANCE
    for p, normals in s.items():
        there = in_d(p)
        if not there:
            unmatched += len(normals)
            continue
        for n in normals:
            back = builtins.max(back, builtins.min(degrees_between(n, r) for r in there))
    return worst, back, off, unmatched


def has_ghost_cells(proxy):
    """Whether any piece of proxy's output has ghost cells (what the data has, not what a filter
    is expected to give: ParaView 5.13's Contour drops them)."""
    proxy.UpdatePipeline()
    data = servermanager.Fetch(proxy)
    ghosts = data.GetCellData().GetArray("vtkGhostType")
    return ghosts is not None and ghosts.GetRange()[1] > 0


def filter_info(proxy, name):
    proxy.UpdatePropertyInformation()
    value = proxy.GetProperty(name).GetData()
    check(value is not None, "%s of %s" % (name, proxy.GetXMLName()))
    return value or 0


def mesh_bytes(mesh):
    """Points (xyz) and connectivity of the mesh, as stored in memory."""
    polys = mesh.GetPolys()
    return (mesh.GetPoints().GetData().GetDataSize() * mesh.GetPoints().GetData().GetDataTypeSize() +
            (polys.GetNumberOfConnectivityIds() + polys.GetNumberOfOffsets()) * 8)


# --- The meshes
sphere = vtkSphereSource()
sphere.SetThetaResolution(96)
sphere.SetPhiResolution(96)
sphere.Update()
box = vtkTessellatedBoxSource()
box.SetLevel(12)
box.QuadsOff()
box.DuplicateSharedPointsOff()
box.SetBounds(-1.0, 1.0, -0.7, 0.7, -0.5, 0.5)
box.Update()
# Faces bulged (p * (1 + 0.1 cos x cos y cos z)): a flat face's normals would
# not depend on the seams; the edges stay sharp (about 80 degrees).
bulged = vtkPolyData()
bulged.DeepCopy(box.GetOutput())
for i in range(bulged.GetNumberOfPoints()):
    x = bulged.GetPoint(i)
    scale = 1.0 + 0.1 * math.cos(x[0]) * math.cos(x[1]) * math.cos(x[2])
    bulged.GetPoints().SetPoint(i, [scale * c for c in x])
flipped = vtkPolyData()
flipped.DeepCopy(sphere.GetOutput())
flipped_cells = 0
points = flipped.GetPoints()
for c in range(flipped.GetNumberOfCells()):
    ids = flipped.GetCell(c).GetPointIds()
    if sum(points.GetPoint(ids.GetId(k))[0] for k in range(ids.GetNumberOfIds())) > 0.0:
        flipped.ReverseCell(c)
        flipped_cells += 1
first = flipped.GetCell(0).GetPointIds()
first_flipped = sum(points.GetPoint(first.GetId(k))[0] for k in range(first.GetNumberOfIds())) > 0.0
print("np %d: %d of %d sphere polygons reversed in the file (cell 0 reversed: %s)"
      % (RANKS, flipped_cells, flipped.GetNumberOfCells(), first_flipped))
check(0 < flipped_cells < flipped.GetNumberOfCells(), "some polygons of the Consistency mesh are reversed")

cases = [("sphere96x96", sphere.GetOutput(), dict(Splitting=0))]
fandisk_path = os.path.join(REAL_MESHES, "fandisk.off")
if check(os.path.exists(fandisk_path), "CGAL's fandisk at %s (LOCALILLUMINATION_REAL_MESHES)" % fandisk_path):
    cases.append(("fandisk", read_off(fandisk_path), dict(Splitting=1, FeatureAngle=30.0)))
cases.append(("box", bulged, dict(Splitting=1, FeatureAngle=30.0)))
cases.append(("flipped-sphere", flipped, dict(Splitting=0, Consistency=1)))

for name, mesh, options in cases:
    reader = XMLPolyDataReader(FileName=[write_single_piece(mesh, name)])
    serial_filter = WeightedSurfaceNormals(Input=reader, **options)
    serial = fetch(serial_filter)
    check(len(serial[0]) >= mesh.GetNumberOfPoints(), "%s: the serial output has the mesh's %d points (or more, "
          "split)" % (name, mesh.GetNumberOfPoints()))
    redistributed = RedistributeDataSet(Input=reader, GenerateGlobalCellIds=1)
    seams = WeightedSurfaceNormals(Input=ExtractSurface(Input=redistributed), **options)
    distributed = fetch(seams)
    worst, back, off, unmatched = compare(serial, distributed)
    sent = filter_info(seams, "LastExchangeBytes")
    print("np %d %s without Ghost Cells Generator: max %.3g degrees from serial (serial to distributed %.3g), "
          "%d of %d points over %g, %d unmatched; %d serial points, %d distributed; rank 0 exchanged %d bytes "
          "(%d seam points), %.2f%% of the mesh's %d bytes"
          % (RANKS, name, worst, back, off, len(distributed[0]), TOLERANCE, unmatched, len(serial[0]),
             len(distributed[0]), sent, filter_info(seams, "LastSeamPoints"), 100.0 * sent / mesh_bytes(mesh),
             mesh_bytes(mesh)))
    check(unmatched == 0, "%s: every distributed point has a serial twin and back (%d unmatched)" % (name, unmatched))
    check(worst <= TOLERANCE and back <= TOLERANCE, "%s: within %g degrees of serial at every point (got %.3g "
          "and %.3g, %d points over)" % (name, TOLERANCE, worst, back, off))
    check(RANKS == 1 or sent > 0, "%s: rank 0 exchanged its seams (%d bytes)" % (name, sent))
    # Only seam data travels: on the meshes of 7k-9k points (2-4 pieces) under 15% of the mesh
    # (a 1M-triangle mesh: see Testing/Benchmarks/SurfaceNormalsMPI.md); the 1.2k-point box's
    # seams are a third of it.
    check(RANKS == 1 or mesh.GetNumberOfPoints() < 5000 or sent < 0.15 * mesh_bytes(mesh),
          "%s: the exchange is a small fraction of the mesh (%d of %d bytes)" % (name, sent, mesh_bytes(mesh)))
    if name == "sphere96x96":
        # Matched by global point ids (Generate Global Ids gives coincident points one id).
        with_ids = WeightedSurfaceNormals(Input=GenerateGlobalIds(Input=ExtractSurface(Input=redistributed)), **options)
        worst, back, off, unmatched = compare(serial, fetch(with_ids))
        print("np %d %s with global point ids: max %.3g degrees from serial, %d unmatched, rank 0 exchanged %d "
              "bytes (%d seam points)" % (RANKS, name, worst, unmatched, filter_info(with_ids, "LastExchangeBytes"),
                                          filter_info(with_ids, "LastSeamPoints")))
        check(worst <= TOLERANCE and back <= TOLERANCE and unmatched == 0, "%s matched by global point ids: within "
              "%g degrees of serial (got %.3g, %d unmatched)" % (name, TOLERANCE, worst, unmatched))
        check(RANKS == 1 or filter_info(with_ids, "LastSeamPoints") > 0, "%s: seam points matched by global ids"
              % name)
        # With a Ghost Cells Generator: the ghost cells are used, nothing is exchanged.
        before = filter_info(seams, "NumberOfExchanges")
        ghosted = WeightedSurfaceNormals(Input=ExtractSurface(Input=GhostCellsGenerator(Input=redistributed)), **options)
        worst, back, off, unmatched = compare(serial, fetch(ghosted))
        print("np %d %s with Ghost Cells Generator: max %.3g degrees from serial, rank 0 exchanged %d bytes in %d "
              "exchanges" % (RANKS, name, worst, filter_info(ghosted, "LastExchangeBytes"),
                             filter_info(ghosted, "NumberOfExchanges")))
        check(worst <= TOLERANCE and unmatched == 0, "%s with ghost cells: within %g degrees of serial (got %.3g, "
              "%d unmatched)" % (name, TOLERANCE, worst, unmatched))
        ghost_input = ExtractSurface(Input=GhostCellsGenerator(Input=redistributed))
        if RANKS > 1 and has_ghost_cells(ghost_input):
            check(filter_info(ghosted, "LastExchangeBytes") == 0 and filter_info(ghosted, "NumberOfExchanges") == 0,
                  "%s with ghost cells: no exchange (%d bytes, %d exchanges)"
                  % (name, filter_info(ghosted, "LastExchangeBytes"), filter_info(ghosted, "NumberOfExchanges")))
        else:
            print("np %d %s: the Ghost Cells Generator's surface has no ghost cells here" % (RANKS, name))
        check(filter_info(seams, "NumberOfExchanges") == before, "the pipeline without ghost cells did not re-execute")
    if name == "flipped-sphere":
        # The pointwise filters on the distributed, reoriented mesh equal serial.
        view, distant, spot = li_testing.two_light_view()
        for label, make, arrays in (
                ("Reflection Vectors", lambda i: ReflectionVectors(Input=i, Lights=[distant, spot],
                                                                   EyePosition=[0, 0, 5]),
                 ("Reflection_0", "NdotL_1", "RdotV_1")),
                ("Phong Shading (CPU)", lambda i: PhongShadingCPU(Input=i, Lights=[distant, spot],
                                                                  EyePosition=[0, 0, 5], Specular=0.5),
                 ("PhongColor",))):
            serial_pointwise, distributed_pointwise = make(serial_filter), make(seams)
            for array in arrays:
                values = []
                for proxy in (serial_pointwise, distributed_pointwise):
                    proxy.UpdatePipeline()
                    data = dsa.WrapDataObject(servermanager.Fetch(proxy))
                    found = numpy.array(data.PointData[array], dtype=numpy.float64).reshape(
                        data.GetNumberOfPoints(), -1)
                    values.append({tuple(p): v for p, v in zip(numpy.array(data.Points), found)})
                worst = max((float(numpy.abs(v - values[0][p]).max()) for p, v in values[1].items()
                             if p in values[0]), default=float("inf"))
                print("np %d %s %s on the distributed %s: max difference from serial %.3g"
                      % (RANKS, label, array, name, worst))
                check(set(values[1]) == set(values[0]), "%s %s: the same points as serial" % (label, array))
                check(worst <= 1e-6, "%s %s: equal to serial (max difference %.3g)" % (label, array, worst))
        del view

# --- Wavelet -> Contour: the image source supplies the ghost level Surface
# Normals asks for (no exchange); serial: the same contour computed whole.
CONTOUR = 157.0
image = vtkRTAnalyticSource()
image.SetWholeExtent(-20, 20, -20, 20, -20, 20)
contour = vtkContourFilter()
contour.SetInputConnection(image.GetOutputPort())
contour.SetValue(0, CONTOUR)
contour.ComputeScalarsOff()
contour.Update()
serial_contour = WeightedSurfaceNormals(Input=XMLPolyDataReader(FileName=[write_single_piece(contour.GetOutput(), "contour")]),
                                Splitting=0)
wavelet = Wavelet(WholeExtent=[-20, 20, -20, 20, -20, 20])
distributed_contour = WeightedSurfaceNormals(Input=Contour(Input=wavelet, ContourBy=["POINTS", "RTData"],
                                                   Isosurfaces=[CONTOUR], ComputeScalars=0), Splitting=0)
worst, back, off, unmatched = compare(fetch(serial_contour), fetch(distributed_contour))
print("np %d Wavelet -> Contour: max %.3g degrees from serial (serial to distributed %.3g), %d unmatched, "
      "rank 0 exchanged %d bytes" % (RANKS, worst, back, unmatched, filter_info(distributed_contour, "LastExchangeBytes")))
check(unmatched == 0, "contour: the same points as serial (%d unmatched)" % unmatched)
check(worst <= TOLERANCE and back <= TOLERANCE, "contour: within %g degrees of serial (got %.3g, %.3g)"
      % (TOLERANCE, worst, back))
contour_ghosts = has_ghost_cells(Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[CONTOUR],
                                         ComputeScalars=0))
print("np %d Wavelet -> Contour: the contour %s ghost cells" % (RANKS, "has" if contour_ghosts else "has no"))
if contour_ghosts:
    check(filter_info(distributed_contour, "LastExchangeBytes") == 0,
          "contour: the image's ghost cells are used, no exchange")
else:
    check(RANKS == 1 or filter_info(distributed_contour, "LastExchangeBytes") > 0,
          "contour without ghost cells: the seams are exchanged")

view = CreateRenderView()
view.ViewSize = li_testing.SCREENSHOT_SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.15]
view.CameraPosition = [0.0, -30.0, 60.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
# The Phong Surface and, as the reference of what compositing alone does,
# ParaView's own Surface representation of the same normals, each with
# ParaView's default Coordinate Shift Scale Method (Always Auto Shift Scale:
# every rank maps its vertices into the unit cube of its own piece's bounds
# before converting them to float, so the pieces' vertices round differently
# from the whole mesh's) and with that mapping off (Disable: every rank
# uploads the same floats as the serial run).
DEFAULT_SHIFT_SCALE = "Always Auto Shift Scale"
differences = {}
for shift_scale in ("Disable", DEFAULT_SHIFT_SCALE):
    for representation in ("Phong Surface", "Surface"):
        images = []
        for label, proxy in (("serial", serial_contour), ("distributed", distributed_contour)):
            display = Show(proxy, view)
            check(display.CoordinateShiftScaleMethod == DEFAULT_SHIFT_SCALE,
                  "%s: ParaView's default Coordinate Shift Scale Method is %s (got %s)"
                  % (representation, DEFAULT_SHIFT_SCALE, display.CoordinateShiftScaleMethod))
            display.CoordinateShiftScaleMethod = shift_scale
            display.ColorArrayName = ["POINTS", ""]
            display.Representation = representation
            display.DiffuseColor = [0.9, 0.6, 0.3]
            display.Specular = 0.8
            display.SpecularPower = 60.0
            if representation == "Phong Surface":
                display.PhongShininess = 60.0
            images.append(li_testing.read_png(li_testing.screenshot(
                view, "MPISurfaceNormalsSeams_contour_%s_%s_%s.np%d" % (
                    representation.replace(" ", ""), shift_scale.replace(" ", ""), label, RANKS))))
            Hide(proxy, view)
            Delete(display)
        difference = numpy.abs(images[0] - images[1]).max(axis=2)
        differences[representation, shift_scale] = difference
        passed, message = li_testing.compare_images(images[1], images[0])
        print("np %d Wavelet -> Contour %s (%s) composited over the ranks against serial: max %.0f/255, %d pixels "
              "over 1/255; %s" % (RANKS, representation, shift_scale, difference.max() * 255,
                                  int(numpy.count_nonzero(difference > 1.5 / 255)), message))
        check(numpy.count_nonzero(images[0].max(axis=2) > 0.2) > 1000, "the contour is in the picture")
        if representation == "Phong Surface":
            check(passed, "contour: the composited Phong Surface (%s) matches the serial image (%s)"
                  % (shift_scale, message))
    if shift_scale == "Disable":
        for representation in ("Phong Surface", "Surface"):
            worst = differences[representation, shift_scale].max()
            check(worst <= 1.0 / 255 + 1e-9, "contour: the composited %s equals the serial image within 1/255 when "
                  "every rank uploads the serial run's vertices (max %.0f/255)" % (representation, worst * 255))
phong, surface = differences["Phong Surface", DEFAULT_SHIFT_SCALE], differences["Surface", DEFAULT_SHIFT_SCALE]
check(phong.max() <= max(surface.max(), 1.0 / 255) + 1e-9 and
      numpy.count_nonzero(phong > 1.5 / 255) <= numpy.count_nonzero(surface > 1.5 / 255),
      "contour: with ParaView's default vertex mapping the Phong Surface differs from serial no more than "
      "ParaView's Surface does")
Delete(view)
del view

# --- ParaView's own sources straight into Surface Normals: each rank makes
# its own piece (the Sphere splits its meridians between the ranks and
# computes each piece's seam meridian anew; ParaView 5.11's Cylinder source
# makes the whole cylinder on rank 0). The serial run: the same source made
# whole, from a one-piece file. Points matched by position within 1e-6.
warnings = []


@calldata_type(VTK_STRING)
def on_warning(caller, event, message):
    warnings.append(message)


def pieces_with_cells(proxy):
    """How many ranks' pieces of proxy's output have cells (a Programmable Filter makes one point per such
    piece; the fetched pieces are appended)."""
    counter = ProgrammableFilter(Input=proxy)
    counter.OutputDataSetType = "vtkPolyData"
    counter.Script = """
from vtkmodules.vtkCommonCore import vtkPoints
points = vtkPoints()
if self.GetInputDataObject(0, 0).GetNumberOfCells() > 0:
    points.InsertNextPoint(0.0, 0.0, 0.0)
self.GetOutputDataObject(0).SetPoints(points)
"""
    counter.UpdatePipeline()
    return servermanager.Fetch(counter).GetNumberOfPoints()


SOURCE_DISTANCE = 1e-6
made = {}
sphere_source = vtkSphereSource()
sphere_source.SetThetaResolution(128)
sphere_source.SetPhiResolution(128)
made["Sphere"] = (sphere_source, lambda: Sphere(ThetaResolution=128, PhiResolution=128))
cylinder_source = vtkCylinderSource()
cylinder_source.SetResolution(128)
made["Cylinder"] = (cylinder_source, lambda: Cylinder(Resolution=128))
for label, (vtk_source, make) in made.items():
    vtk_source.Update()
    serial_source = fetch(WeightedSurfaceNormals(Input=XMLPolyDataReader(
        FileName=[write_single_piece(vtk_source.GetOutput(), label.lower() + "-source")])))
    # (Not named `source`: in pvbatch a Programmable Filter's script runs in this module and
    # defines that name.)
    made_source = make()
    ranks_with_cells = pieces_with_cells(made_source)
    normals = WeightedSurfaceNormals(Input=made_source)
    normals.GetClientSideObject().AddObserver("WarningEvent", on_warning)
    del warnings[:]
    worst, back, off, unmatched = compare(serial_source, fetch(normals), SOURCE_DISTANCE)
    print("np %d %s source (%d of %d ranks make a piece) into Surface Normals: max %.3g degrees from serial "
          "(serial to distributed %.3g), %d unmatched, rank 0 matched %d seam points, %d warning(s)"
          % (RANKS, label, ranks_with_cells, RANKS, worst, back, unmatched, filter_info(normals, "LastSeamPoints"),
             len(warnings)))
    check(unmatched == 0, "%s source: every point has a serial twin and back (%d unmatched)" % (label, unmatched))
    check(worst <= TOLERANCE and back <= TOLERANCE, "%s source: within %g degrees of serial at every point (got "
          "%.3g and %.3g)" % (label, TOLERANCE, worst, back))
    check(not warnings, "%s source: no warning (got %s)" % (label, warnings))
    theirs = compare(serial_source, fetch(GenerateSurfaceNormals(Input=made_source)), SOURCE_DISTANCE)
    print("np %d %s source into ParaView's Generate Surface Normals: max %.3g degrees from serial"
          % (RANKS, label, theirs[0]))
    if label == "Sphere" and ranks_with_cells > 1:
        # Exact coordinates: the seam meridian's copies do not match.
        normals.SeamTolerance = 0.0
        del warnings[:]
        worst, back, off, unmatched = compare(serial_source, fetch(normals), SOURCE_DISTANCE)
        print("np %d Sphere source with Seam Tolerance 0 (exact coordinates): max %.3g degrees from serial, "
              "%d warning(s): %s" % (RANKS, worst, len(warnings), warnings))
        check(worst > 0.1, "Sphere source, exact coordinates: the seam meridian is off (%.3g degrees)" % worst)
        check(len(warnings) == 1 and "match none of its points" in warnings[0],
              "Sphere source, exact coordinates: one warning about the unmatched seam points (got %s)" % warnings)

# --- CGAL's fandisk redistributed, every other rank's coordinates moved by
# one unit in the last place (as pieces written by different programs can
# be): within the tolerance, the serial answer; with exact coordinates not.
if os.path.exists(fandisk_path):
    nudged = ProgrammableFilter(Input=ExtractSurface(Input=RedistributeDataSet(Input=XMLPolyDataReader(
        FileName=[write_single_piece(read_off(fandisk_path), "fandisk")]))))
    nudged.OutputDataSetType = "vtkPolyData"
    nudged.Script = """
import numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk
piece = self.GetOutputDataObject(0)
piece.ShallowCopy(self.GetInputDataObject(0, 0))
rank = vtkMultiProcessController.GetGlobalController().GetLocalProcessId()
if rank % 2 == 1 and piece.GetPoints() is not None:
    x = vtk_to_numpy(piece.GetPoints().GetData())
    moved = numpy.nextafter(x, numpy.inf)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(moved, deep=1))
    piece.SetPoints(points)
"""
    serial_fandisk = fetch(WeightedSurfaceNormals(Input=XMLPolyDataReader(
        FileName=[write_single_piece(read_off(fandisk_path), "fandisk")])))
    one_ulp = WeightedSurfaceNormals(Input=nudged)
    one_ulp.GetClientSideObject().AddObserver("WarningEvent", on_warning)
    for tolerance in (1e-6, 0.0):
        one_ulp.SeamTolerance = tolerance
        del warnings[:]
        worst, back, off, unmatched = compare(serial_fandisk, fetch(one_ulp), SOURCE_DISTANCE)
        print("np %d fandisk, odd ranks moved by one ulp, Seam Tolerance %g: max %.3g degrees from serial (serial to "
              "distributed %.3g), %d unmatched, %d warning(s)" % (RANKS, tolerance, worst, back, unmatched,
                                                                  len(warnings)))
        if tolerance > 0.0:
            check(unmatched == 0 and worst <= TOLERANCE and back <= TOLERANCE and not warnings,
                  "fandisk moved by one ulp: within %g degrees of serial, no warning (got %.3g, %.3g, %s)"
                  % (TOLERANCE, worst, back, warnings))
        elif RANKS > 1:
            check(worst > 0.1 and len(warnings) == 1, "fandisk moved by one ulp, exact coordinates: off at the seams "
                  "(%.3g degrees) with one warning (got %s)" % (worst, warnings))

# --- Seams that cannot be matched: each rank moves its piece's points by its
# own 1e-4 relative (a Programmable Filter), far beyond the tolerance, so the
# pieces' boundary points lie on each other's boundaries but match none of
# each other's points: one warning, with the count. Then only rank 1 moves
# its points above z = 0.3: the rest of its seams match, and the warning
# still comes, with the count of the points that do not.


def moved_sphere(script):
    moved = ProgrammableFilter(Input=ExtractSurface(Input=RedistributeDataSet(Input=XMLPolyDataReader(
        FileName=[write_single_piece(sphere.GetOutput(), "sphere96x96")]))))
    moved.OutputDataSetType = "vtkPolyData"
    moved.Script = """
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from vtkmodules.vtkCommonCore import vtkPoints
piece = self.GetOutputDataObject(0)
piece.ShallowCopy(self.GetInputDataObject(0, 0))
rank = vtkMultiProcessController.GetGlobalController().GetLocalProcessId()
if piece.GetPoints() is not None:
    points = vtkPoints()
    points.DeepCopy(piece.GetPoints())
    for i in range(points.GetNumberOfPoints()):
        x = points.GetPoint(i)
""" + script + """
    piece.SetPoints(points)
"""
    return moved


def unmatched_count(messages):
    """The count the one unmatched-seams warning states (-1 without exactly that one warning)."""
    found = [re.search(r"(\d+) piece boundary points", w) for w in messages
             if "match none of its points" in w and "Ghost Cells Generator" in w]
    return int(found[0].group(1)) if len(found) == 1 and found[0] and len(messages) == 1 else -1


del warnings[:]
seams.GetClientSideObject().AddObserver("WarningEvent", on_warning)
seams.FeatureAngle = 31.0  # re-executes (Splitting is off: the same normals)
seams.UpdatePipeline()
check(not warnings, "no warning where the seams match (got %s)" % warnings)


def moved_warnings(label, script):
    """The warnings of Surface Normals (Splitting off) on the sphere moved by `script`; prints them."""
    del warnings[:]
    normals = WeightedSurfaceNormals(Input=moved_sphere(script), Splitting=0)
    normals.GetClientSideObject().AddObserver("WarningEvent", on_warning)
    normals.UpdatePipeline()
    print("np %d %s: rank 0 matched %d seam points, %d warning(s): %s"
          % (RANKS, label, filter_info(normals, "LastSeamPoints"), len(warnings), warnings))
    return list(warnings), filter_info(normals, "LastSeamPoints")


apart, _ = moved_warnings("pieces moved apart",
                          "        points.SetPoint(i, [c * (1.0 + 1e-4 * (rank + 1)) for c in x])")
check(unmatched_count(apart) > 0 if RANKS > 1 else not apart, "one warning that the seams cannot be matched, with "
      "the count and what to add (got %s)" % apart)
part, matched = moved_warnings("rank 1 moved above z = 0.3",
                               "        points.SetPoint(i, [c * (1.0 + 1e-4) for c in x] if rank == 1 and x[2] > 0.3 "
                               "else x)")
if RANKS > 1:
    check(matched > 0, "the rest of the seams match (%d seam points on rank 0)" % matched)
    check(unmatched_count(part) > 0, "one warning with the count of the points that do not match, even though "
          "others matched (got %s)" % part)

# Under MPI neither sys.exit nor os._exit ends pvbatch cleanly (mpiexec reports
# an improper exit): with no view alive, end normally to pass, raise to fail.
print("%d checks failed" % len(failures) if failures else "all checks passed")
sys.stdout.flush()
if failures:
    raise RuntimeError("%d checks failed" % len(failures))
