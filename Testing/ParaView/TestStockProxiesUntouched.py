# pvbatch / pvpython TestStockProxiesUntouched.py: the plugin never replaces a
# proxy ParaView ships, and ParaView's own normals filter still works with the
# plugin loaded.
# 1. Every proxy the plugin's XML declares (group, name) is absent from
#    ParaView's definitions before the plugin loads, and no filter or source
#    of the plugin has the label of one of ParaView's (the menus list both).
# 2. ParaView's own normals filter (5.11: Generate Surface Normals; 5.13 and
#    later: Surface Normals) runs after LoadPlugin: its object is ParaView's
#    class, and its normals on a sphere are the sphere's within its accuracy.
# 3. Weighted Surface Normals is the plugin's filter on every version; on
#    ParaView 5.11, SurfaceNormals is its deprecated alias (hidden), and on
#    5.13 and later ParaView's filter.
import glob
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from li_testing import SOURCE_DIR, check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402


def definitions():
    """{(group, name): label} of every proxy definition the session knows."""
    manager = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
    result = {}
    iterator = manager.NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        element = iterator.GetProxyDefinition()
        label = element.GetAttribute("label") if element else None
        result[(iterator.GetGroupName(), iterator.GetProxyName())] = label or iterator.GetProxyName()
        iterator.GoToNextItem()
    return result


version = (servermanager.vtkSMProxyManager.GetVersionMajor(), servermanager.vtkSMProxyManager.GetVersionMinor())
stock = definitions()
check(len(stock) > 500, "ParaView's own definitions are listed before the plugin loads (%d)" % len(stock))
STOCK_NORMALS_LABEL = "Generate Surface Normals" if version < (5, 12) else "Surface Normals"
check(any(g == "filters" and label == STOCK_NORMALS_LABEL for (g, _), label in stock.items()),
      "ParaView %d.%d's own normals filter (%s) is among them" % (version + (STOCK_NORMALS_LABEL,)))

# --- 1. The plugin's proxies are new, and so are its menu labels ---------------
declared = []
for path in sorted(glob.glob(os.path.join(SOURCE_DIR, "Plugin", "ParaView", "*.xml"))):
    root = ElementTree.parse(path).getroot()
    for group in root.iter("ProxyGroup"):
        for proxy in group:
            if proxy.tag.endswith("Proxy") and proxy.get("name"):
                declared.append((group.get("name"), proxy.get("name"), proxy.get("label"), os.path.basename(path)))
check(len(declared) >= 10, "the plugin's XML declares its proxies (%d)" % len(declared))
legacy_alias = version < (5, 12)
for group, name, label, path in declared:
    if path == "LocalIlluminationLegacy.xml" and not legacy_alias:
        continue  # not part of the plugin built for this ParaView
    check((group, name) not in stock, "%s declares %s/%s, which ParaView %d.%d ships: loading the plugin would "
          "replace it" % ((path, group, name) + version))
    if group in ("filters", "sources") and label and path != "LocalIlluminationLegacy.xml":
        clashes = [n for (g, n), stock_label in stock.items() if g == group and stock_label == label]
        check(not clashes, "%s/%s's label %r is the label of ParaView's %s" % (group, name, label, clashes))

simple.LoadPlugin(os.environ["LOCALILLUMINATION_PLUGIN"], remote=False)
loaded = definitions()
for group, name, label, path in declared:
    if path == "LocalIlluminationLegacy.xml" and not legacy_alias:
        check((group, name) not in loaded or loaded[(group, name)] == stock.get((group, name)),
              "ParaView %d.%d: the plugin adds no %s/%s of its own" % (version + (group, name)))
        continue
    check((group, name) in loaded, "the plugin's %s/%s is defined after LoadPlugin" % (group, name))
for key, label in stock.items():
    check(loaded.get(key) == label, "ParaView's %s/%s keeps its definition (label %r, now %r)"
          % (key + (label, loaded.get(key))))

# --- 2. ParaView's own normals filter, with the plugin loaded --------------------
RADIUS = 1.5
sphere = simple.Sphere(Radius=RADIUS, ThetaResolution=64, PhiResolution=32)
extract = simple.ExtractSurface(Input=sphere)
if version < (5, 12):
    stock_filter = simple.GenerateSurfaceNormals(Input=extract, Splitting=0)
else:
    stock_filter = simple.SurfaceNormals(Input=extract, Splitting=0)
stock_filter.UpdatePipeline()
stock_class = stock_filter.GetClientSideObject().GetClassName()
check(stock_class == "vtkPPolyDataNormals", "ParaView's normals filter is ParaView's class (got %s)" % stock_class)
data = dsa.WrapDataObject(servermanager.Fetch(stock_filter))
normals = data.PointData["Normals"]
check(not isinstance(normals, dsa.VTKNoneArray), "ParaView's normals filter gives Normals")
if not isinstance(normals, dsa.VTKNoneArray):
    points = numpy.array(data.Points, dtype=numpy.float64)
    n = numpy.array(normals, dtype=numpy.float64)
    exact = points / numpy.linalg.norm(points, axis=1)[:, None]
    worst = math.degrees(numpy.arccos(numpy.clip(numpy.sum(n * exact, axis=1), -1, 1)).max())
    print("ParaView %d.%d's own normals filter (%s) with the plugin loaded: %d points, worst %.3g degrees from "
          "the sphere's normal" % (version + (stock_class, len(points), worst)))
    check(len(points) == sphere.GetDataInformation().GetNumberOfPoints(), "one normal per point")
    # vtkPolyDataNormals averages unweighted face normals: on this 64x32 sphere
    # its worst point (at a pole's fan) is off by about 1.4 degrees.
    check(worst < 3.0, "ParaView's normals are the sphere's within 3 degrees (%.3g)" % worst)

# --- 3. The plugin's filter under its names ------------------------------------
ours = simple.WeightedSurfaceNormals(Input=extract)
ours.UpdatePipeline()
check(ours.GetClientSideObject().GetClassName() == "vtkSurfaceNormals",
      "WeightedSurfaceNormals is vtkSurfaceNormals (got %s)" % ours.GetClientSideObject().GetClassName())
alias = simple.SurfaceNormals(Input=extract)
alias.UpdatePipeline()
expected = "vtkSurfaceNormals" if legacy_alias else "vtkPPolyDataNormals"
check(alias.GetClientSideObject().GetClassName() == expected,
      "ParaView %d.%d: SurfaceNormals is %s (got %s)" % (version + (expected,
                                                                      alias.GetClientSideObject().GetClassName())))
finish()
