"""python3 BenchmarkTable.py RESULT.json OUTPUT.md TITLE COMMAND

Writes a Google Benchmark JSON result (with the counters median_ms, floor_ms,
x_floor) as a Markdown table, with the machine it ran on."""
import json
import os
import sys

result_path, output_path, title, command = sys.argv[1:5]
with open(result_path) as f:
    result = json.load(f)
context = result["context"]
rows = []
for b in result["benchmarks"]:
    if b.get("run_type") == "aggregate":
        continue
    rows.append(b)

smp_backend = os.environ.get("VTK_SMP_BACKEND_IN_USE", "Sequential")
lines = ["# " + title, ""]
lines.append("Command: `%s`. Machine: %s, %d CPUs at %.0f MHz, load average %s (shared). The filters and "
             "this benchmark are compiled Release (-O3); the VTK they run in is ParaView 5.11's (Debian, -O0); "
             "the filters' loops run on vtkSMPTools (backend %s; `threads` column: 1 with the default Sequential "
             "backend, else VTK_SMP_MAX_THREADS with VTK_SMP_BACKEND_IN_USE=STDThread). Date: %s." % (
                 command, context.get("host_name", "?"), context.get("num_cpus", 0), context.get("mhz_per_cpu", 0),
                 " ".join("%.2f" % x for x in context.get("load_avg", [])), smp_backend, context.get("date", "?")))
lines.append("")
lines.append("`floor` is the time to move the pass's bytes (inputs read once, outputs written once) at the "
             "bandwidth of a STREAM-like triad measured in the same run on the same number of threads as the "
             "filter; `x floor` is the median time over it. `median ms` times a re-execution (a light moved): "
             "the filter writes into the memory of its previous output arrays (`ReuseOutputArrays`, on by "
             "default). `first ms` is the first execution, which allocates the output arrays and pays their "
             "first-touch page faults; `fresh triad GB/s` is the triad with a newly allocated output array in "
             "every run, the bandwidth such a first execution can reach.")
lines.append("")
lines.append("| benchmark | median ms | floor ms | x floor | triad GB/s | threads | first ms | fresh triad GB/s |")
lines.append("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
fresh = {}
for b in rows:
    if b["name"].startswith("Triad/"):
        fresh[b["name"].split("/")[1]] = b.get("triad_fresh_GBps", float("nan"))
for b in rows:
    if "median_ms" not in b:
        continue
    lines.append("| %s | %.2f | %.2f | %.1f | %.1f | %d | %.1f | %.1f |" % (
        b["name"], b["median_ms"], b.get("floor_ms", float("nan")), b.get("x_floor", float("nan")),
        b.get("triad_GBps", float("nan")), int(b.get("threads", 1)), b.get("first_ms", float("nan")),
        fresh.get(b["name"].split("/")[1], float("nan"))))
with open(output_path, "w") as f:
    f.write("\n".join(lines) + "\n")
print("wrote", output_path)
