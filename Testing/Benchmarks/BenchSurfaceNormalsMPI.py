# mpiexec -np N pvbatch BenchSurfaceNormalsMPI.py [--resolution R] [--repeat K] [--out FILE.md]
#
# Surface Normals on a distributed sphere of about 2 R^2 triangles (R = 709:
# 1.0M) WITHOUT a Ghost Cells Generator, the pipeline of the README's
# "Running in parallel (MPI)":
#     reader (one .vtp piece) -> RedistributeDataSet -> Extract Surface -> Surface Normals
# Each execution is started by a property change (FeatureAngle, which does
# not change the output with Splitting off: every rank's filter is Modified()
# and re-executes) and timed from rank 0 up to the data information gathered
# from every rank, so the slowest rank counts. Printed: the median over K
# executions with the seam exchange (the default) and without it (SeamExchange
# off: wrong at the seams, the cost of the pieces alone), and the bytes
# exchanged (sent + received) by rank 0, by the rank that moved the most and
# by all ranks, also as fractions of the whole mesh's bytes (float points,
# 64-bit connectivity). With --out, one row per run is appended to FILE.md
# (Scripts/benchmark.sh writes the header and runs N = 1, 2, 4). Timings are
# only as good as the machine is idle: take them on a quiet machine.
import argparse
import os
import statistics
import sys
import time

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

parser = argparse.ArgumentParser()
parser.add_argument("--resolution", type=int, default=709)
parser.add_argument("--repeat", type=int, default=7)
parser.add_argument("--out", default="")
parser.add_argument("--mesh-dir", default=os.environ.get("TMPDIR", "/tmp"))
parser.add_argument("--plugin", default=os.environ.get("LOCALILLUMINATION_PLUGIN", ""))
args, _ = parser.parse_known_args()

RANKS = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
LoadPlugin(args.plugin, remote=False, ns=globals())

# The whole mesh in one file piece: read on rank 0, distributed by ParaView.
path = os.path.join(args.mesh_dir, "BenchSurfaceNormalsMPI_sphere%d.vtp" % args.resolution)
sphere = vtkSphereSource()
sphere.SetThetaResolution(args.resolution)
sphere.SetPhiResolution(args.resolution)
sphere.Update()
mesh = sphere.GetOutput()
polys = mesh.GetPolys()
mesh_bytes = mesh.GetNumberOfPoints() * 12 + (polys.GetNumberOfConnectivityIds() + polys.GetNumberOfOffsets()) * 8
writer = vtkXMLPolyDataWriter()
writer.SetFileName(path)
writer.SetInputData(mesh)
writer.Write()

surface = ExtractSurface(Input=RedistributeDataSet(Input=XMLPolyDataReader(FileName=[path])))
surface.UpdatePipeline()
normals = WeightedSurfaceNormals(Input=surface, Splitting=0)


def information(name):
    normals.UpdatePropertyInformation()
    return int(normals.GetProperty(name).GetData() or 0)


rows = {}
for exchange in (1, 0):
    normals.SeamExchange = exchange
    normals.UpdatePipeline()
    times = []
    for i in range(args.repeat):
        normals.FeatureAngle = 30.0 + 0.5 * (i % 2 == 0)
        start = time.perf_counter()
        normals.UpdatePipeline()
        cells = normals.GetDataInformation().GetNumberOfCells()  # gathered from every rank
        times.append(time.perf_counter() - start)
    rows[exchange] = dict(median=statistics.median(times), fastest=min(times), cells=cells,
                          rank0=information("LastExchangeBytes"), most=information("LastExchangeBytesMax"),
                          total=information("LastExchangeBytesTotal"), seam=information("LastSeamPoints"))
    r = rows[exchange]
    print("np %d, seam exchange %s: median %.1f ms (fastest %.1f) of %d executions, %d triangles; bytes exchanged: "
          "rank 0 %d (%d seam points), most by one rank %d (%.3f%% of the mesh's %d bytes), all ranks %d (%.3f%%)"
          % (RANKS, "on" if exchange else "off", 1e3 * r["median"], 1e3 * r["fastest"], args.repeat, r["cells"],
             r["rank0"], r["seam"], r["most"], 100.0 * r["most"] / mesh_bytes, mesh_bytes, r["total"],
             100.0 * r["total"] / mesh_bytes))
if args.out:
    on, off = rows[1], rows[0]
    with open(args.out, "a") as f:
        f.write("| %d | %d | %.1f | %.1f | %d | %d (%.2f%%) | %d (%.2f%%) |\n" % (
            RANKS, on["cells"], 1e3 * on["median"], 1e3 * off["median"], on["rank0"], on["most"],
            100.0 * on["most"] / mesh_bytes, on["total"], 100.0 * on["total"] / mesh_bytes))
sys.stdout.flush()
