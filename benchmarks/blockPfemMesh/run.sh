#!/usr/bin/env bash
# Times blockPfemMesh on a block of 10^6 particles (benchmarks/blockPfemMesh/case) and
# prints its wall time and peak memory. Builds nothing: give the folder of the built
# applications as the argument, or set PFEM_BIN_DIR (etc/bashrc does).
#     benchmarks/blockPfemMesh/run.sh [BIN_DIR]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin=${1:-${PFEM_BIN_DIR:-$here/../../build/bin}}
mesher="$bin/blockPfemMesh"
[[ -x "$mesher" ]] || { echo "run.sh: $mesher is not built (pass the bin folder or set PFEM_BIN_DIR)" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "run.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }

# Run on a copy: the case in the source tree stays clean.
work=$(mktemp -d "${TMPDIR:-/tmp}/blockPfemMeshBenchmark.XXXXXX")
trap 'rm -rf "$work"' EXIT
cp -r "$here/case" "$work/case"

if ! /usr/bin/time -v "$mesher" -case "$work/case" >"$work/log" 2>"$work/time"; then
  cat "$work/log" "$work/time" >&2
  exit 1
fi

nodes=$(sed -n 's/^Nodes: \([0-9]*\) .*/\1/p' "$work/log")
triangles=$(sed -n 's/^Nodes: .*, \([0-9]*\) triangles.*/\1/p' "$work/log")
phases=$(sed -n 's/^Wall time [0-9.]* s (\(.*\))$/\1/p' "$work/log")
wall=$(sed -n 's/^[[:space:]]*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/time")
peakKiB=$(sed -n 's/^[[:space:]]*Maximum resident set size (kbytes): //p' "$work/time")
vtuBytes=$(stat -c %s "$work/case/0/pfem.vtu")

printf '%-28s %s\n' "nodes" "$nodes" \
  "triangles" "$triangles" \
  "wall time (m:ss)" "$wall" \
  "  of which" "$phases" \
  "peak memory (MB)" "$((peakKiB / 1024))" \
  "0/pfem.vtu (MB)" "$((vtuBytes / 1024 / 1024))"
