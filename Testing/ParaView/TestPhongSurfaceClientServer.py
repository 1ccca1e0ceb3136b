# pvpython TestPhongSurfaceClientServer.py [file|source]: the Phong Surface
# rendered by a pvserver under MPI equals the builtin render (issue #22,
# client-server row). The script renders the scene in its builtin session,
# then starts `mpiexec --allow-run-as-root --oversubscribe -np 2 pvserver` on
# a free port under the same X display, connects to it, loads the plugin on
# both sides, sets Remote Render Threshold 0 (the server renders, IceT
# composites its two ranks, the client receives the image) and renders the
# same scene again; the two images must agree within 1/255 per channel.
# The scene: a 128 x 128 sphere -> Weighted Surface Normals -> Phong Surface
# with the plugin's own fields set (Phong Shininess 200, Blinn-Phong, Use
# Global Ambient), so that the server's image depends on them; a spot and a
# distant light; 256 x 256.
#   file    the sphere written to one .vtp piece, which ParaView's reader
#           hands to rank 0 alone: the server draws the builtin's mesh and
#           normals; what is compared is the client-server rendering path.
#   source  ParaView's Sphere source itself: under MPI it makes one piece per
#           rank, whose copies of the theta = 0 meridian differ in their last
#           bits (sin 2 pi != 0); Weighted Surface Normals matches their seam
#           points within its Seam Tolerance, so the normals, and the image,
#           are the builtin ones (with exact matching: 3/255 on 77 pixels of
#           that seam).
import os
import signal
import socket
import subprocess
import sys
import time
import types

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import li_testing  # noqa: E402
import li_views  # noqa: E402
from li_testing import check, finish  # noqa: E402

import numpy  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

MODE = sys.argv[1] if len(sys.argv) > 1 else "file"
PLUGIN = os.environ["LOCALILLUMINATION_PLUGIN"]
MPIEXEC = os.environ.get("LOCALILLUMINATION_MPIEXEC", "mpiexec")
PVSERVER = os.environ.get("LOCALILLUMINATION_PVSERVER", "pvserver")
RANKS = 2
MAX_DIFFERENCE = 1.0  # in 1/255
CONNECT_TIMEOUT = 90.0  # seconds for the server to listen
STEM = "PhongSurfaceClientServer_%s" % MODE
CAMERA = [0.3, 0.4, 3.2]
os.makedirs(li_testing.OUTPUT_DIR, exist_ok=True)
if not check(MODE in ("file", "source"), "mode is 'file' or 'source' (got %r)" % MODE):
    finish()


def sphere_mesh():
    """The pipeline's input: one file piece, or the Sphere source."""
    if MODE == "source":
        return Sphere(ThetaResolution=128, PhiResolution=128)
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    source = vtkSphereSource()
    source.SetThetaResolution(128)
    source.SetPhiResolution(128)
    source.Update()
    path = li_testing.write_single_piece(source.GetOutput(), STEM + "_sphere")
    return XMLPolyDataReader(FileName=[path])


def render_scene(where):
    """Builds the scene in the active session and returns its screenshot."""
    normals = WeightedSurfaceNormals(Input=sphere_mesh())
    normals.Splitting = 0
    view = li_views.make_view(background=(0.1, 0.1, 0.15))
    view.RemoteRenderThreshold = 0.0  # with a server: the server renders
    display = Show(normals, view)
    display.ColorArrayName = ["POINTS", ""]
    display.Representation = "Phong Surface"
    display.DiffuseColor = [0.9, 0.6, 0.3]
    display.AmbientColor = [0.9, 0.6, 0.3]
    display.Ambient = 0.3
    display.Specular = 0.8
    display.PhongShininess = 200.0
    display.SpecularModel = "Blinn-Phong"
    display.UseGlobalAmbient = 1
    display.GlobalAmbient = [0.05, 0.05, 0.1]
    li_views.set_camera(view, CAMERA)
    li_views.scene_light(AddLight(view=view), "spot", [1.5, 1.5, 2.0], cone=25.0, exponent=4.0,
                         attenuation=[1.0, 0.1, 0.0], color=[1.0, 0.8, 0.6])
    li_views.scene_light(AddLight(view=view), "distant", [-1.0, 0.5, 1.0], intensity=0.4)
    image = li_views.shot(view, "%s.%s" % (STEM, where))
    Delete(display)
    Delete(view)
    return image


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def listening(log_path):
    """Whether the server's log says it accepts connections."""
    with open(log_path) as text:
        return "Accepting connection" in text.read()


def stop(server):
    """Waits briefly for the server to exit, then ends its process group (the
    mpiexec this script started; pvserver 5.11 does not always exit when the
    Python client disconnects)."""
    try:
        server.wait(timeout=5)
    except subprocess.TimeoutExpired:
        os.killpg(server.pid, signal.SIGTERM)
        server.wait(timeout=30)


# --- builtin ----------------------------------------------------------------
LoadPlugin(PLUGIN, remote=False, ns=globals())
builtin = render_scene("builtin")
Disconnect()

# --- client-server ----------------------------------------------------------
port = free_port()
log_path = os.path.join(li_testing.OUTPUT_DIR, STEM + ".pvserver.log")
log = open(log_path, "w")
# pvpython initialized MPI as a singleton, which put Open MPI's and PMIx's
# variables into this process's environment: a child mpiexec that inherits
# them takes itself for part of that job and starts nothing.
environment = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
server = subprocess.Popen([MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np", str(RANKS), PVSERVER,
                           "--server-port=%d" % port], stdout=log, stderr=subprocess.STDOUT, env=environment,
                          start_new_session=True)
# Connect once the server says it listens (its log's "Accepting connection").
deadline = time.time() + CONNECT_TIMEOUT
while time.time() < deadline and server.poll() is None and not listening(log_path):
    time.sleep(0.2)
started = time.time()
connection = Connect("localhost", port) if server.poll() is None else None
print("connected after %.1f s" % (time.time() - started))
if not check(connection is not None, "connected to pvserver on port %d (its log: %s)" % (port, log_path)):
    if server.poll() is None:
        os.killpg(server.pid, signal.SIGTERM)
    finish()
partitions = servermanager.ActiveConnection.GetNumberOfDataPartitions()
check(partitions == RANKS, "the server has %d ranks (got %d)" % (RANKS, partitions))
LoadPlugin(PLUGIN, remote=True, ns=globals())
LoadPlugin(PLUGIN, remote=False, ns=globals())
started = time.time()
remote = render_scene("server")
print("server render %.1f s" % (time.time() - started))
started = time.time()
Disconnect()
stop(server)
print("server stopped after %.1f s" % (time.time() - started))
log.close()

d = li_views.difference(remote, builtin)
differ = li_views.differing(remote, builtin)
count = int(numpy.count_nonzero(differ))
lit = int(numpy.count_nonzero(builtin.max(axis=2) > 0.2))
print("%s: pvserver (%d ranks, server-side rendering) vs builtin: max %.0f/255, %d pixels over 1/255 "
      "(%d lit pixels)" % (MODE, RANKS, d, count, lit))
check(lit > 0.1 * builtin.shape[0] * builtin.shape[1], "%s: the sphere is drawn" % MODE)
if MODE == "file":
    check(d <= MAX_DIFFERENCE + 1e-6, "file: the server's image differs from the builtin one by %.0f/255 on %d "
          "pixels" % (d, count))
    finish()

# source: where the pixels that differ are. The two ranks' pieces meet at
# the meridians theta = 0 and 180 degrees (the plane y = 0); the copies of
# theta = 0 (sin 2 pi != 0) are those that differ. A pixel whose ray hits the
# sphere within half a facet of that meridian (|y| < pi r / 128, x > 0) is
# the seam's.
camera = types.SimpleNamespace(CameraPosition=CAMERA, CameraFocalPoint=[0.0, 0.0, 0.0], CameraViewUp=[0.0, 1.0, 0.0],
                               CameraViewAngle=30.0)  # render_scene's (the session is closed)
origins, rays = li_views.perspective_rays(camera, li_views.SIZE, li_views.SIZE)
near, _, closest = li_views.sphere_hits(origins, rays, [0.0, 0.0, 0.0], 0.5)
hits = origins + near[..., None] * rays
seam = (closest < 1.0) & (numpy.abs(hits[..., 1]) < numpy.pi * 0.5 / 128) & (hits[..., 0] > 0.0)
off_seam = int(numpy.count_nonzero(differ & ~seam))
print("source: %d of the %d pixels over 1/255 lie within half a facet of the theta = 0 seam, %d elsewhere"
      % (count - off_seam, count, off_seam))
check(off_seam == 0, "source: %d pixels off the pieces' seam differ from the builtin image" % off_seam)
check(d <= MAX_DIFFERENCE + 1e-6, "source: the server's image differs from the builtin one by %.0f/255 on %d "
      "pixels" % (d, count))
finish()
