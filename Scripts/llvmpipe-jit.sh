#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# llvmpipe-jit.sh [BUILD_DIR]: what llvmpipe compiles for the benchmark's
# 16-mixed-light frame, per mapper (vtkPhongMapper specialized, with
# specialization off, and VTK's default). For the largest compiled function of
# each, the fragment shader, it counts the x86 instructions, the uniform
# components loaded by an emulated 8-lane gather (8 scalar loads and inserts
# each), and the vector divisions and square roots. The all-features shader is
# a loop: its counts are those of the code, run once per light.
#
# A diagnostic for BenchPhongMapper's figures, not a test: Linux, x86-64 and
# llvmpipe only; needs objdump (binutils) and python3. Run after a build:
#   bash Scripts/llvmpipe-jit.sh build
set -euo pipefail
build=${1:-build}
bench="$build/Testing/Benchmarks/BenchPhongMapper"
[ -x "$bench" ] || { echo "llvmpipe-jit.sh: no $bench; build first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "| mapper | instructions | uniform components gathered | vdivps | vsqrtps |"
echo "|---|---:|---:|---:|---:|"
for mapper in specialized all-features vtk; do
  mkdir "$tmp/$mapper"
  xvfb-run -a "$bench" --dump-jit "$tmp/$mapper" "$mapper" 2>/dev/null
  for bin in "$tmp/$mapper"/*.bin; do
    objdump -D -b binary -mi386:x86-64 "$bin"
  done | python3 -c '
import re, sys
functions, current = [], []
for line in sys.stdin:
    fields = line.rstrip("\n").split("\t")
    if len(fields) < 3:
        continue
    current.append(fields[2].strip())
    if fields[2].strip() == "ret":
        functions.append(current)
        current = []
code = max(functions + [current], key=len)
def count(pattern):
    return sum(1 for i in code if re.match(pattern, i))
# An emulated gather loads each of the 8 lanes with vmovd or vpinsrd from memory.
lanes = count(r"vmovd\s+(0x[0-9a-f]+)?\(%") + count(r"vpinsrd\s+\$0x[0-3],(0x[0-9a-f]+)?\(%")
print("| %s | %d | %d | %d | %d |" % (sys.argv[1], len(code), lanes // 8,
      count(r"vdivps"), count(r"vsqrtps")))
' "$mapper"
done
echo
echo "Mesa $(dpkg-query -W -f '${Version}' libgl1-mesa-dri 2>/dev/null || echo '?') (llvmpipe), $(nproc) cores."
