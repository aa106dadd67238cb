#!/usr/bin/env bash
# granularImpact benchmark (issue 10, item 4): the 50 degree case of
# tutorials/granularImpact at four particle spacings, H/10, H/15 (the tutorial's), H/17.5
# (H = 0.3 m, the block's height) and H/20 by default, run to t = 2.5 s as the tutorial
# (on the noSlip bed the 50 degree peak comes at about 1.5 s). Prints a table: particles,
# steps (retries), the solver's wall time and the process's CPU time, the first contact,
# the peak of the normal force on the obstacle (0.05 s running median, as
# plotGranularImpact.py takes it) and its time, the largest single-step force and its time,
# and how far the peak moved from the previous spacing. See README.md.
#
# One case at a time (the machine is shared). The applications come from
# ${PFEM_BIN_DIR:-<repo>/build/bin}.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=${PFEM_BIN_DIR:-$repo/build/bin}
python=/usr/bin/python3

usage() {
  cat <<USAGE
Usage: benchmarks/granularImpact/run.sh [-quick] [-levels "L1 L2 ..."] [-maxCo C] [-keep] [-help]

  -quick           H/10 and H/15 only
  -levels "..."    the spacings as H/L (default "10 15 17.5 20")
  -maxCo C         the Courant number of system/controlDict (default the tutorial's, 0.5)
  -keep            keep the temporary case folders (their path is printed)
  -help            print this and exit

Applications from \${PFEM_BIN_DIR:-<repo>/build/bin} (now: $bin).
USAGE
}

keep=no
levels=(10 15 17.5 20)  # H / spacing
maxCo=""
while (($#)); do
  case "$1" in
    -quick | --quick) levels=(10 15) ;;
    -keep | --keep) keep=yes ;;
    -levels | --levels)
      [[ $# -ge 2 ]] || { echo "run.sh: -levels needs a list" >&2; exit 1; }
      read -r -a levels <<<"$2"
      shift
      ;;
    -maxCo | --maxCo)
      [[ $# -ge 2 ]] || { echo "run.sh: -maxCo needs a value" >&2; exit 1; }
      maxCo=$2
      shift
      ;;
    -help | --help | -h) usage; exit 0 ;;
    *) echo "run.sh: unknown option '$1'" >&2; usage >&2; exit 1 ;;
  esac
  shift
done

theta=50
endTime=2.5

. "$here/../BenchmarkFunctions"
requireApplications "$bin" blockPfemMesh pfemFoamLikeSolver

makeWorkFolder granularImpact "$keep"


status=0
for level in "${levels[@]}"; do
  case=$work/h$level
  mkdir -p "$case"
  cp -r "$repo/tutorials/granularImpact/system" "$repo/tutorials/granularImpact/constant" "$case/"
  height=$(sed -En 's/^blockHeight[[:space:]]+([^;]+);.*/\1/p' "$case/system/flume")
  setEntry "$case/system/flume" theta "$theta"
  setEntry "$case/system/blockPfemMeshDict" spacing "$($python -c "print($height / $level)")"
  setEntry "$case/system/controlDict" endTime "$endTime"
  [[ -z "$maxCo" ]] || setEntry "$case/system/controlDict" maxCo "$maxCo"
  echo "  H/$level: $case" >&2
  "$bin/blockPfemMesh" -case "$case" >"$case/log.blockPfemMesh" 2>&1 || {
    echo "run.sh: blockPfemMesh failed, see $case/log.blockPfemMesh" >&2
    status=1
    continue
  }
  /usr/bin/time -f '%e %U' -o "$case/time.txt" nice "$bin/pfemFoamLikeSolver" -case "$case" \
    >"$case/log.pfemFoamLikeSolver" 2>&1 || {
    echo "run.sh: the solver failed at H/$level; the end of its log:" >&2
    tail -n 3 "$case/log.pfemFoamLikeSolver" >&2
    status=1
  }
done

# The table, from each case's logs and postProcessing/wallForce force.dat.
"$python" - "$repo/tutorials/granularImpact" "$work" "${levels[@]}" <<'PYTHON'
import os
import re
import sys

import numpy as np

tutorial, work, levels = sys.argv[1], sys.argv[2], sys.argv[3:]
sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, tutorial)
from forceHistory import running_median  # the peak as the tutorial takes it


print("| spacing | particles | steps (retries) | solver wall [s] | CPU [s] | first contact [s] "
      "| peak Fn [N] | its time [s] | peak moved | largest step force [N] (time) |")
print("|---|---|---|---|---|---|---|---|---|---|")
previous = None
for level in levels:
    case = f"{work}/h{level}"
    mesh = open(f"{case}/log.blockPfemMesh").read()
    particles = re.search(r"wall nodes, (\d+) particles", mesh).group(1)
    log = open(f"{case}/log.pfemFoamLikeSolver").read()
    run = re.search(r"after (\d+) steps \((\d+) step retries\)", log)
    wall = re.search(r"wall time ([0-9.]+) s", log)
    elapsed, cpu = open(f"{case}/time.txt").read().split()[-2:]
    folder = sorted(os.listdir(f"{case}/postProcessing/wallForce"), key=float)[0]
    data = np.loadtxt(f"{case}/postProcessing/wallForce/{folder}/force.dat", ndmin=2)
    t, fn = data[:, 0], data[:, 3] * 0.3  # [N] over the flume's 0.3 m
    smooth = running_median(t, fn)
    k, raw = int(np.argmax(smooth)), int(np.argmax(fn))
    contact = t[np.argmax(fn > 0.01 * smooth[k])]
    moved = "—" if previous is None else (
        f"{100 * (smooth[k] - previous[0]) / previous[0]:+.1f}%, {smooth[k] - previous[0]:+.1f} N, "
        f"{t[k] - previous[1]:+.3f} s")
    failed = "" if run else " (failed at t = %.3f s)" % t[-1]
    print(f"| H/{level} | {particles} | {run.group(1) + ' (' + run.group(2) + ')' if run else '—'} "
          f"| {wall.group(1) if wall else '—'} | {cpu} | {contact:.3f} | {smooth[k]:.1f}{failed} "
          f"| {t[k]:.3f} | {moved} | {fn[raw]:.0f} ({t[raw]:.3f}) |")
    previous = (smooth[k], t[k])
PYTHON
exit $status
