# pvpython Scripts/ConvertBunny00.py [OFF] [OUT]: converts CGAL's bunny00.off
# (Debian's libcgal-demo, unpacked by Scripts/setup.sh into
# build/_deps/cgal-meshes) into the VTK XML PolyData file the demo reads:
# float points, 32-bit triangle ids, raw binary appended data, LZMA-compressed.
#
#   pvpython Scripts/ConvertBunny00.py build/_deps/cgal-meshes/bunny00.off Data/Meshes/bunny00.vtp
#
# Coordinates are kept as in the OFF file. The output is deterministic.
import os
import sys

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

here = os.path.dirname(os.path.abspath(__file__))
source = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "build", "_deps", "cgal-meshes", "bunny00.off")
out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "Data", "Meshes", "bunny00.vtp")

with open(source) as f:
    words = f.read().split()
if words[0] != "OFF":
    raise SystemExit("%s: not an OFF file" % source)
points, faces = int(words[1]), int(words[2])
xyz = numpy.array(words[4:4 + 3 * points], dtype=numpy.float32).reshape(points, 3)
cells = numpy.array(words[4 + 3 * points:], dtype=numpy.int64)
if cells.size != 4 * faces or numpy.any(cells.reshape(faces, 4)[:, 0] != 3):
    raise SystemExit("%s: expected %d triangles only" % (source, faces))
ids = cells.reshape(faces, 4)[:, 1:]
if ids.min() < 0 or ids.max() >= points or not numpy.all(numpy.isfinite(xyz)):
    raise SystemExit("%s: a point id out of range or a non-finite coordinate" % source)

mesh = vtkPolyData()
mesh.SetPoints(vtkPoints())
mesh.GetPoints().SetData(numpy_to_vtk(xyz, deep=True))
polys = vtkCellArray()
polys.SetData(3, numpy_to_vtkIdTypeArray(ids.ravel().astype(numpy.int64), deep=True))
polys.ConvertTo32BitStorage()
mesh.SetPolys(polys)

writer = vtkXMLPolyDataWriter()
writer.SetFileName(out)
writer.SetInputData(mesh)
writer.SetDataModeToAppended()
writer.EncodeAppendedDataOff()  # raw binary, not base64
writer.SetCompressorTypeToLZMA()
writer.SetCompressionLevel(9)
writer.SetHeaderTypeToUInt32()
if not writer.Write():
    raise SystemExit("could not write %s" % out)
print("%s: %d points, %d triangles, %d bytes" % (out, points, faces, os.path.getsize(out)))
