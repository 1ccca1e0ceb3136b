"""python3 Report.py BENCHMARK_DIR COMMAND

Writes BENCHMARK_DIR/REPORT.md from the results the benchmarks wrote there
(SurfaceNormals.{md,csv,png}, ReflectionVectors.{md,json}, PhongMapper.{md,csv,png}):
the machine, every target of the issues with its measured value, each peer's
ratio, the plots of time against error, and the full tables."""
import csv
import datetime
import json
import os
import platform
import subprocess
import sys

bench_dir, command = sys.argv[1:3]


def path(name):
    return os.path.join(bench_dir, name)


def read(name):
    """A benchmark's page, or a line saying it is missing."""
    if not os.path.exists(path(name)):
        return "*data missing: the benchmarks wrote no %s.*" % name
    with open(path(name)) as f:
        return f.read()


def machine():
    model = "?"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    memory = "?"
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal"):
                memory = "%.0f GiB" % (int(line.split()[1]) / 2**20)
    load = " ".join("%.2f" % x for x in os.getloadavg())
    return "%s, %d logical CPUs, %s, Linux %s; load average %s (1, 5, 15 min) when the report was written; " \
           "the machine is shared." % (model, os.cpu_count(), memory, platform.release(), load)


def demote(markdown):
    """Headings one level down, so that a benchmark's page nests in the report."""
    out = []
    for line in markdown.splitlines():
        out.append("#" + line if line.startswith("#") else line)
    return "\n".join(out)


def fmt(x, digits=3):
    return ("%." + str(digits) + "g") % x


def load_csv(name):
    """The rows of a benchmark's CSV, or [] when the benchmark wrote none."""
    if not os.path.exists(path(name)):
        return []
    with open(path(name), newline="") as f:
        return list(csv.DictReader(f))


def target(issue, what, measured, met):
    lines.append("| %s | %s | %s | %s |" % (issue, what, measured, met))


def missing(issue, what, source):
    """A target whose data is missing is not met, and says so."""
    target(issue, what, "data missing (%s)" % source, "no")


def quantile(values, q):
    """The q-quantile, interpolated between order statistics as BenchPhongMapper does."""
    values = sorted(values)
    at = q * (len(values) - 1)
    i = int(at)
    j = min(i + 1, len(values) - 1)
    return values[i] + (at - i) * (values[j] - values[i])


# --- issue #13: Surface Normals with its defaults (SurfaceNormalsDefaults.csv) ---
DEFAULTS_CSV = "SurfaceNormalsDefaults.csv"
# The meshes of at least 50k triangles the defaults section runs: a target row
# is printed for each even when its data is missing.
DEFAULTS_LARGE_MESHES = ["armadillo", "bunny00", "refined_elephant", "sphere 500x500", "sphere 1000x1000",
                         "sphere 1416x1416"]
DEFAULTS_4M_SPHERE = "sphere 1416x1416"


def defaults_rows():
    """The rows of SurfaceNormalsDefaults.csv, or [] if it is missing."""
    return load_csv(DEFAULTS_CSV)


def defaults_ms(rows, mesh, key, threads):
    """Median ms of a row (mesh, key, threads), None if missing or failed."""
    for r in rows:
        if r["mesh"] == mesh and r["key"] == key and r["threads"] == str(threads):
            if r["median_ms"] and not r["status"].startswith(("failed", "not built")):
                return float(r["median_ms"])
    return None


def defaults_ms_text(ms):
    """Milliseconds without an exponent: 3 significant digits, whole ms from 100 up."""
    return "%.0f" % ms if ms >= 100 else fmt(ms)


def defaults_target_rows():
    """Issue #13's four targets as rows of the targets table, on every mesh of at least 50k triangles."""
    rows = defaults_rows()
    triangles = {r["mesh"]: int(r["triangles"]) for r in rows}
    meshes = [m for m in DEFAULTS_LARGE_MESHES if triangles.get(m, 50000) >= 50000]
    meshes += sorted(m for m, t in triangles.items() if t >= 50000 and m not in meshes)
    mismatch = {r["mesh"] for r in rows if r["status"].startswith("POINT COUNT MISMATCH")}

    def name(mesh):
        return "%s (%s triangles)" % (mesh, "{:,}".format(triangles[mesh])) if mesh in triangles else mesh

    def row(target, mesh, a, b, label_a, label_b, limit, at_least):
        if a is None or b is None:
            return "| #13 defaults | %s: %s | %s | no (data missing) |" % (name(mesh), target, "n/a")
        ratio = a / b
        met = ratio >= limit if at_least else ratio <= limit
        note = "; output point counts differ from a VTK peer's" if mesh in mismatch else ""
        return "| #13 defaults | %s: %s | %s %s ms, %s %s ms: %sx%s | %s |" % (
            name(mesh), target, label_a, defaults_ms_text(a), label_b, defaults_ms_text(b), fmt(ratio), note,
            "yes" if met else "no")

    out = []
    for mesh in meshes:
        d1 = defaults_ms(rows, mesh, "defaults", 1)
        kernel = defaults_ms(rows, mesh, "kernel", 1)
        out.append(row("defaults on 1 thread >= 8x faster than VTK 9.1's vtkPolyDataNormals defaults on 1 thread "
                       "(Debian's optimized build, Sequential)", mesh, defaults_ms(rows, mesh, "vtk91", 1), d1,
                       "VTK 9.1", "ours", 8, True))
        out.append(row("defaults <= 6x the kernel (Splitting and Consistency off)", mesh, d1, kernel,
                       "defaults", "kernel", 6, False))
        out.append(row("re-execution with moved points (cells unchanged) <= 4x the kernel", mesh,
                       defaults_ms(rows, mesh, "moved", 1), kernel, "moved points", "kernel", 4, False))
    sphere = DEFAULTS_4M_SPHERE
    out.append(row("defaults on 2 threads >= 1.6x faster than on 1 thread", sphere,
                   defaults_ms(rows, sphere, "defaults", 1), defaults_ms(rows, sphere, "defaults", 2),
                   "1 thread", "2 threads", 1.6, True))
    return out


def deforming_target_rows():
    """Issue #23's targets on every mesh of at least 50k triangles, each with the bound that stops it beside it:
    a moved re-execution without class change <= 3x the kernel (bound: the moved-points bound / kernel), a first
    execution no slower than the previous build's against the same run's VTK 9.1, and the 2M-triangle sphere
    >= 10x faster than VTK 9.1 (bound: VTK 9.1 / (topology bound + moved-points bound))."""
    rows = defaults_rows()
    triangles = {r["mesh"]: int(r["triangles"]) for r in rows}
    meshes = [m for m in DEFAULTS_LARGE_MESHES if triangles.get(m, 50000) >= 50000]
    meshes += sorted(m for m, t in triangles.items() if t >= 50000 and m not in meshes)

    def name(mesh):
        return "%s (%s triangles)" % (mesh, "{:,}".format(triangles[mesh])) if mesh in triangles else mesh

    def ms(mesh, key, threads=1):
        return defaults_ms(rows, mesh, key, threads)

    out = []
    for mesh in meshes:
        moved, kernel, bound = ms(mesh, "moved"), ms(mesh, "kernel"), ms(mesh, "moved-bound")
        target = "re-execution with moved points, no edge changing class (the split reused) <= 3x the kernel"
        if moved is None or kernel is None:
            out.append("| #23 deforming | %s: %s | n/a | no (data missing) |" % (name(mesh), target))
        else:
            met = moved / kernel <= 3
            beside = "" if met or bound is None else "; bound: the moved-points bound is %sx the kernel" % fmt(
                bound / kernel)
            out.append("| #23 deforming | %s: %s | moved points %s ms, kernel %s ms: %sx%s | %s |" % (
                name(mesh), target, defaults_ms_text(moved), defaults_ms_text(kernel), fmt(moved / kernel), beside,
                "yes" if met else "no"))
        d1, v91 = ms(mesh, "defaults"), ms(mesh, "vtk91")
        p1, p91 = ms(mesh, "previous-defaults"), ms(mesh, "previous-vtk91")
        target = "a first execution no slower than the previous build's, against the same run's VTK 9.1"
        if d1 is None or v91 is None or p1 is None or p91 is None:
            out.append("| #23 deforming | %s: %s | %s | no (%s) |" % (
                name(mesh), target, "n/a" if d1 is None or v91 is None else "VTK 9.1 / ours %sx" % fmt(v91 / d1),
                "no previous build's run in SurfaceNormalsDefaults.csv" if p1 is None or p91 is None
                else "data missing"))
        else:
            out.append("| #23 deforming | %s: %s | VTK 9.1 / ours %sx, the previous build's %sx | %s |" % (
                name(mesh), target, fmt(v91 / d1), fmt(p91 / p1), "yes" if v91 / d1 >= p91 / p1 else "no"))
    sphere = "sphere 1000x1000"
    d1, v91 = ms(sphere, "defaults"), ms(sphere, "vtk91")
    topology, bound = ms(sphere, "topology"), ms(sphere, "moved-bound")
    target = "the whole defaults >= 10x faster than VTK 9.1's vtkPolyDataNormals defaults (1 thread, Sequential)"
    if d1 is None or v91 is None:
        out.append("| #23 deforming | %s: %s | n/a | no (data missing) |" % (name(sphere), target))
    else:
        met = v91 / d1 >= 10
        beside = "" if met or topology is None or bound is None else (
            "; bound: VTK 9.1 / (topology bound + moved-points bound) = %sx" % fmt(v91 / (topology + bound)))
        out.append("| #23 deforming | %s: %s | VTK 9.1 %s ms, ours %s ms: %sx%s | %s |" % (
            name(sphere), target, defaults_ms_text(v91), defaults_ms_text(d1), fmt(v91 / d1), beside,
            "yes" if met else "no"))
    return out


def defaults_builds_line():
    """Which build each peer of the defaults section is."""
    return ("- Builds of the Surface Normals defaults section (issue #13): ours is this project's Release build; "
            "its `vtkPolyDataNormals` peers are ParaView's VTK 9.2 (Debian's -O0 build, in the benchmark's process, "
            "Sequential) and Debian's optimized VTK 9.1 (`libvtk9.1`, in a process of its own, "
            "`BenchSurfaceNormalsVTK91`, Sequential and TBB at 2 threads).")


lines = ["# Benchmark report", ""]
lines.append("Written by `%s` on %s UTC." % (command, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M")))
lines.append("")
lines.append("- Machine: " + machine())
lines.append("- Builds: this project and the benchmarks' plain loops are Release (-O3, no -march); the VTK and "
             "ParaView peers are Debian's ParaView 5.11 build of VTK 9.2, compiled -O0, so ratios against VTK "
             "filters are inflated; Open3D is Debian's -O2 build; the renderer is Mesa's llvmpipe under Xvfb.")
lines.append(defaults_builds_line())
lines.append("- Each benchmark states its own run counts (medians of several runs) and measures its peers and "
             "its memory floor in the same process, so that load on the shared machine slows both alike.")
lines.append("")

# --- targets --------------------------------------------------------------
lines += ["## Targets", "", "| issue | target | measured | met |", "| --- | --- | --- | --- |"]

normals = load_csv("SurfaceNormals.csv")
largest = {}
for r in normals:
    largest[r["family"]] = max(largest.get(r["family"], 0), int(r["triangles"]))
plain = {r["mesh"]: r for r in normals if r["method"].startswith("plain")}
normals_reported = set()
for r in normals:
    if (r["weighting"] == "max" and r["accumulation"] == "double" and r["threads"] == "2"
            and r["method"].startswith("li::PointNormals") and int(r["triangles"]) == largest[r["family"]]
            and r["family"] != "bunny"):
        ms = float(r["median_ms"])
        x_floor = float(r["x_floor"])
        peer = plain.get(r["mesh"])
        speedup = float(peer["median_ms"]) / ms if peer else float("nan")
        peer_name = ("the plain loop (%s weighting, %s, %s thread%s)" % (
            peer["weighting"].lower(), peer["method"].split(", ", 1)[-1], peer["threads"],
            "" if peer["threads"] == "1" else "s") if peer else "the plain loop (not measured)")
        normals_reported.add(r["family"])
        target("#3 normals", "Max (double sums) on %s (%d triangles), 2 threads: <= 3x floor, >= 2x %s" % (
                   r["family"], int(r["triangles"]), peer_name),
               "%s ms: %sx floor, %sx the plain loop" % (fmt(ms), fmt(x_floor), fmt(speedup)),
               "yes" if x_floor <= 3 and speedup >= 2 else "no")
for family in ("UV sphere", "icosphere", "jittered icosphere"):
    if family not in normals_reported:
        missing("#3 normals", "Max on the largest %s, 2 threads: <= 3x floor, >= 2x the plain loop" % family,
                "no such row in SurfaceNormals.csv")
lines += defaults_target_rows()
lines += deforming_target_rows()

reflection = {}
if os.path.exists(path("ReflectionVectors.json")):
    for b in json.load(open(path("ReflectionVectors.json")))["benchmarks"]:
        if b.get("run_type") != "aggregate" and "x_floor" in b:
            reflection[b["name"].split("/iterations")[0]] = b
# BenchReflectionVectors' ArgsProduct: points x lights.
for name in ("%s/%d/%d" % (kind, points, count) for kind in ("ReflectionVectors", "ReflectionOnly")
             for count in (1, 8) for points in (1 << 20, 1 << 22)):
    b = reflection.get(name)
    if b is None:
        missing("#4 reflection", "%s: <= 2x floor" % name, "not in ReflectionVectors.json")
        continue
    target("#4 reflection", "%s: <= 2x floor" % name,
           "%s ms: %sx floor (a re-execution; the first, which allocates the output arrays: %s ms)" % (
               fmt(b["median_ms"]), fmt(b["x_floor"]), fmt(b.get("first_ms", float("nan")))),
           "yes" if b["x_floor"] <= 2 else "no")

mapper = load_csv("PhongMapper.csv")
frames, rounds = {}, {}
for r in mapper:
    if r["table"] == "frame":
        frames[(r["mapper"], r["lights"])] = float(r["ms"])
    elif r["table"] == "round" and r["lights"] == "1":
        rounds.setdefault(r["round"], {})[r["mapper"]] = float(r["ms"])
ratios = [m["VTK default"] / m["vtkPhongMapper"] for m in rounds.values()
          if "VTK default" in m and "vtkPhongMapper" in m]
one_light = "1 distant light: no slower than VTK's default mapper (VTK default / vtkPhongMapper >= 1 beyond the noise)"
vtk1, phong1 = frames.get(("VTK default", "1")), frames.get(("vtkPhongMapper", "1"))
if ratios:
    low, median, high = (quantile(ratios, q) for q in (0.25, 0.5, 0.75))
    medians = " (medians of the interleaved frames: %s vs %s ms)" % (fmt(phong1), fmt(vtk1)) if vtk1 and phong1 else ""
    target("#5 mapper", one_light,
           "ratio %s, interquartile range %s to %s over %d alternating rounds%s" % (
               fmt(median), fmt(low), fmt(high), len(ratios), medians),
           "yes" if low >= 1 else "no" if high < 1 else "within noise")
else:
    missing("#5 mapper", one_light, "no 1-light rounds in PhongMapper.csv")
sixteen = "16 mixed lights: specialized >= 1.5x faster than all-features"
spec16, all16 = frames.get(("vtkPhongMapper", "16")), frames.get(("vtkPhongMapper specialization off", "16"))
if spec16 and all16:
    target("#5 mapper", sixteen, "%s vs %s ms (%sx)" % (fmt(spec16), fmt(all16), fmt(all16 / spec16)),
           "yes" if all16 / spec16 >= 1.5 else "no")
else:
    missing("#5 mapper", sixteen, "no 16-light frames in PhongMapper.csv")

# --- issue #14: the mirror-reflection term (PhongMapper.csv, table "environment") ---
# "environment-bound": VTK's own mapper with parts of the term's GLSL added,
# each over the plain VTK frame (the bound beside the 10% target).
environment, bound = {}, {}
for r in mapper:
    if r["table"] == "environment":
        environment.setdefault((r["mapper"], r["lights"]), []).append(float(r["ms"]))
    elif r["table"] == "environment-bound":
        bound.setdefault(r["mapper"], []).append(float(r["ms"]))
term_target = "mirror reflection: the term adds at most 10% to the 1-light frame (term on / plain <= 1.10)"
term = environment.get(("term on", "1"))
if term:
    low, median, high = (quantile(term, q) for q in (0.25, 0.5, 0.75))
    target("#14 reflection", term_target,
           "ratio %s, interquartile range %s to %s over %d alternating rounds (16 lights: %s)" % (
               fmt(median), fmt(low), fmt(high), len(term),
               fmt(quantile(environment[("term on", "16")], 0.5)) if ("term on", "16") in environment else "n/a"),
           "yes" if high <= 1.10 else "no" if low > 1.10 else "within noise")
else:
    missing("#14 reflection", term_target, "no environment rounds in PhongMapper.csv")
bound_target = ("mirror reflection, the bound beside the 10% target: the equirectangular mapping's arithmetic alone "
                "(the twin's Reflect, normalization, frame and two atan, no texel read; VTK's mapper + that / plain "
                "VTK), and one texelFetch per fragment alone (the floor of any read)")
if all(key in bound for key in ("arithmetic alone", "one texelFetch", "control")):
    low, median, high = (quantile(bound["arithmetic alone"], q) for q in (0.25, 0.5, 0.75))
    others = "; ".join("%s %s" % (key, fmt(quantile(bound[key], 0.5)))
                       for key in ("one texelFetch", "arithmetic + texture()", "SampleEnvironment") if key in bound)
    target("#14 reflection", bound_target,
           "arithmetic alone: ratio %s, interquartile range %s to %s (%s; control %s to %s)" % (
               fmt(median), fmt(low), fmt(high), others, fmt(min(bound["control"])), fmt(max(bound["control"]))),
           "arithmetic alone above the target" if low > 1.10 else
           "arithmetic alone below the target" if high <= 1.10 else
           "arithmetic alone at the target (within noise): nothing left for the read")
else:
    missing("#14 reflection", bound_target, "no environment-bound rounds in PhongMapper.csv")
for lights in ("1", "16"):
    kr0_target = ("mirror reflection, %s light%s: nothing measurable with kr = 0 (environment present / plain "
                  "within the control pair's range)" % (lights, "" if lights == "1" else "s"))
    kr0, control = environment.get(("kr = 0", lights)), environment.get(("control", lights))
    if kr0 and control:
        median = quantile(kr0, 0.5)
        lo, hi = min(control), max(control)
        target("#14 reflection", kr0_target,
               "ratio %s; two identical mappers in the same run: %s to %s" % (fmt(median), fmt(lo), fmt(hi)),
               "yes" if lo <= median <= hi else "no")
    else:
        missing("#14 reflection", kr0_target, "no kr = 0 or control rounds in PhongMapper.csv")
lines.append("")
lines.append("The 1-light target is judged on the spread measured in the same run: BenchPhongMapper renders "
             "alternating rounds of the two mappers (which goes first alternates) and takes each round's ratio. "
             "Met when the whole interquartile range of those ratios is at or above 1; \"within noise\" when "
             "it contains 1; \"no\" when it lies below 1.")
lines.append("")
if os.path.exists(path("PhongMapperJit.md")):
    lines.append("What llvmpipe runs for the 16-light frame (`bash Scripts/llvmpipe-jit.sh`, the largest compiled "
                 "function of each mapper, its fragment shader):")
    lines.append("")
    lines.append(read("PhongMapperJit.md").strip())
    lines.append("")
    lines.append("These count compiled code, not work per fragment: the all-features shader is one loop over the "
                 "lights, whose body (counted once here) runs once per light, 16 times in this frame, while the "
                 "specialized shader and VTK's repeat each light's code, so their counts include every light.")
    lines.append("")
    lines.append("llvmpipe executes both sides of every branch under a lane mask, so the all-features shader pays "
                 "for the position, attenuation and cone code of every light: that is what specialization removes, "
                 "and the shading-cost column of the mapper table below is its ratio. The frame ratio also carries "
                 "the cost both shaders share: rasterizing the 1M one-pixel triangles (the lighting-off frame), "
                 "and loading every uniform component with an emulated 8-lane gather, constant index or not.")
    lines.append("")

# --- peers ----------------------------------------------------------------
lines += ["## Peers", ""]
lines.append("Peer time / ours (above 1: ours is faster), largest meshes; from the tables below.")
lines.append("")
text = read("SurfaceNormals.md")
start = text.find("## Speed-up of li::PointNormals Max")
if start < 0:
    lines.append("*data missing: no speed-up table in SurfaceNormals.md.*")
else:
    end = text.find("## ", start + 3)
    lines.append(demote(text[start:end].strip()))
lines.append("")
lines.append("### Phong mapper against VTK's default mapper (frame time, 1M triangles at 1024x1024)")
lines.append("")
lines.append("| lights | VTK default ms | vtkPhongMapper ms | VTK default / vtkPhongMapper |")
lines.append("| --- | ---: | ---: | ---: |")
for lights in ("1", "4", "16", "64"):
    v, p = frames.get(("VTK default", lights)), frames.get(("vtkPhongMapper", lights))
    if v and p:
        lines.append("| %s | %s | %s | %s |" % (lights, fmt(v), fmt(p), fmt(v / p)))
lines.append("")
lines.append("VTK's default mapper evaluates a smaller model (it ignores the lights' ambient and specular "
             "colours and the renderer's ambient; see the README), so this ratio compares cost, not equal work.")
lines.append("")

# --- plots ----------------------------------------------------------------
lines += ["## Time against error", ""]
lines.append("Point normals: median time against the max angular error from the analytic sphere normal, every "
             "method and peer.")
lines.append("")
lines.append("![normals](SurfaceNormals.png)")
lines.append("")
lines.append("Phong mapper: frame time against the error from the CPU twin (ray-cast exact sphere), per vertex "
             "and per fragment, over the sphere's tessellation.")
lines.append("")
lines.append("![mapper](PhongMapper.png)")
lines.append("")
lines.append("Reflection vectors and the CPU Phong twin have no time-against-error trade-off to plot: both "
             "evaluate the model exactly in their precision (the float reflection pass agrees with the "
             "double one within 2e-6, `TestCore` `ReflectionVectors.*`; the Phong twin is double), so "
             "their table has times only.")
lines.append("")
if os.path.exists(path("ReflectionVectors.png")):
    lines.append("Reflection vectors and CPU Phong: time against the error from the double-precision evaluation.")
    lines.append("")
    lines.append("![reflection](ReflectionVectors.png)")
    lines.append("")

# --- full tables ----------------------------------------------------------
lines += ["## Full results", ""]
for name in ("SurfaceNormals.md", "ReflectionVectors.md", "PhongMapper.md"):
    lines.append(demote(demote(read(name).strip())))
    lines.append("")
for name in ("SurfaceNormalsDefaults.md", "SurfaceNormalsMPI.md"):
    if os.path.exists(path(name)):
        lines.append(demote(demote(read(name).strip())))
        lines.append("")

with open(path("REPORT.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("wrote", path("REPORT.md"))
