#!/usr/bin/env bash
# Dam-break benchmark: front error against wall time (doc/theory.md, "Cost of a step").
# See README.md.
#
# For particle spacings a/8, a/16, a/32 (and a/64 with -fine), a = 0.05715 m, it copies
# tutorials/damBreak to a temporary folder, sets `spacing` in system/blockPfemMeshDict and
# endTime 0.2, runs blockPfemMesh, times the whole pfemFoamLikeSolver process, scores the
# front with compareFront, and reads the counts and the time split from the solver's log.
# Prints a Markdown table; when every run succeeded it writes results.md and
# frontErrorVsWallTime.png next to this script and fills README.md's Results section.
# The applications come from ${PFEM_BIN_DIR:-<repo>/build/bin}.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=${PFEM_BIN_DIR:-$repo/build/bin}
a=0.05715
endTime=0.2

usage() {
  cat <<EOF
Usage: benchmarks/damBreak/run.sh [-fine] [-repeat N] [-keep] [-help]

  -fine      also run a/64 (8192 particles, 4 times a/32's, and more steps: much longer)
  -repeat N  run the solver N times per spacing and report the shortest wall time (5)
  -keep      keep the temporary case folders (their path is printed)
  -help   print this and exit

Runs tutorials/damBreak at spacings a/8, a/16, a/32 (a = $a m) to t = $endTime s with the
applications in \${PFEM_BIN_DIR:-<repo>/build/bin} (now: $bin) and writes
$here/results.md and frontErrorVsWallTime.png.
EOF
}

levels=(8 16 32)
keep=no
repeat=5
arguments=("$@")
for ((k = 0; k < ${#arguments[@]}; ++k)); do
  argument=${arguments[k]}
  case "$argument" in
    -fine) levels+=(64) ;;
    -keep) keep=yes ;;
    -repeat)
      repeat=${arguments[k + 1]:-}
      ((k += 1))
      [[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: -repeat needs a whole number >= 1" >&2; exit 1; }
      ;;
    -help | --help | -h) usage; exit 0 ;;
    *) echo "run.sh: unknown option '$argument'" >&2; usage >&2; exit 1 ;;
  esac
done

for application in blockPfemMesh pfemFoamLikeSolver compareFront; do
  [[ -x "$bin/$application" ]] || {
    echo "run.sh: no $bin/$application; build it (ninja -C <build> $application) or set" \
      "PFEM_BIN_DIR" >&2
    exit 1
  }
done
[[ -x /usr/bin/python3 ]] || { echo "run.sh: needs Debian's /usr/bin/python3 (matplotlib)" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/pfemBench-damBreak.XXXXXX")
if [[ "$keep" == no ]]; then trap 'rm -rf -- "$work"' EXIT; fi

# setEntry, copyDamBreakCase, maxDrift, frontScores.
. "$here/damBreakCase.sh"

# The first match of the extended regex PATTERN's group 1 in FILE, or nothing.
firstMatch() {
  sed -En "s/$2/\1/p" "$1" | head -n 1
}

failures=()
fail() {
  echo "run.sh: $*" >&2
  failures+=("$*")
}

# How fast the host is now: the shortest of 3 runs of a fixed awk loop, before and after the
# runs (on a shared host the same binary's times move by 20-30% from one minute to the next;
# the loop moves with them, 0.16-0.17 s when the 2-core machine of these notes is quiet).
hostCheck() {
  local best=""
  for _ in 1 2 3; do
    local start end
    start=$(date +%s.%N)
    awk 'BEGIN { for (i = 0; i < 1e7; i++) s += i }'
    end=$(date +%s.%N)
    best=$(awk -v s="$start" -v e="$end" -v b="$best" 'BEGIN { t = e - s; if (b == "" || t < b) b = t; printf "%.3f", b }')
  done
  echo "$best"
}
hostBefore=$(hostCheck)

# One row per run, tab-separated, for the table and the plot.
data="$work/results.tsv"
: >"$data"
for level in "${levels[@]}"; do
  spacing=$(awk -v a="$a" -v n="$level" 'BEGIN { printf "%.10g", a / n }')
  case="$work/damBreak-a$level"
  copyDamBreakCase "$repo" "$case"
  setEntry "$case/system/blockPfemMeshDict" spacing "$spacing"
  setEntry "$case/system/controlDict" endTime "$endTime"
  setEntry "$case/system/controlDict" startFrom startTime  # each repeat from 0/
  # compareFront needs the tutorial's frontPosition function `front`; add it to the copy
  # if the tutorial does not have one (yet).
  if ! grep -q frontPosition "$case/system/controlDict"; then
    if grep -Eq '^[[:space:]]*functions\b' "$case/system/controlDict"; then
      fail "tutorials/damBreak/system/controlDict has functions but no frontPosition 'front'"
      break
    fi
    printf '\nfunctions\n{\n    front { type frontPosition; material water; direction (1 0); }\n}\n' \
      >>"$case/system/controlDict"
  fi

  echo "a/$level: spacing $spacing m in $case" >&2
  "$bin/blockPfemMesh" -case "$case" >"$case/log.blockPfemMesh" 2>&1 || {
    fail "blockPfemMesh failed at a/$level, see $case/log.blockPfemMesh"
    continue
  }
  # "Nodes: 241 (113 wall nodes, 128 particles), ..."
  particles=$(firstMatch "$case/log.blockPfemMesh" '^Nodes: [0-9]+ \([0-9]+ wall nodes, ([0-9]+) particles\).*')

  # The whole process: start-up, reading, every step, every write; the shortest of
  # $repeat runs (the solver is deterministic: every run computes the same thing, and the
  # shortest is the one the machine's other work disturbed least).
  wall=""
  status=0
  for ((run = 0; run < repeat; ++run)); do
    start=$(date +%s.%N)
    "$bin/pfemFoamLikeSolver" -case "$case" -overwrite >"$case/log.pfemFoamLikeSolver" 2>&1 ||
      status=$?
    end=$(date +%s.%N)
    ((status == 0)) || break
    wall=$(awk -v s="$start" -v e="$end" -v w="$wall" \
      'BEGIN { t = e - s; if (w == "" || t < w) w = t; printf "%.3f", w }')
  done
  if ((status != 0)); then
    fail "pfemFoamLikeSolver failed (exit status $status) at a/$level; the end of its log:"
    tail -n 5 "$case/log.pfemFoamLikeSolver" >&2
    continue
  fi

  log="$case/log.pfemFoamLikeSolver"
  steps=$(firstMatch "$log" '^End of run at t = .* after ([0-9]+) steps.*')
  remeshes=$(firstMatch "$log" '^ +remeshes +([0-9]+) .*')
  iterationsPerStep=$(firstMatch "$log" '^ +nonlinear iterations +[0-9]+ \(([0-9.]+) per step\).*')
  drift=$(maxDrift "$log")
  split=$(sed -En 's/^ +wall time ([0-9.]+) s: meshing ([0-9.]+), assembly ([0-9.]+), linear solve ([0-9.]+), output ([0-9.]+), other ([-0-9.]+).*/\1 \2 \3 \4 \5 \6/p' "$log" | head -n 1)
  if [[ -z "$particles" || -z "$steps" || -z "$remeshes" || -z "$iterationsPerStep" ||
    -z "$drift" || -z "$split" ]]; then
    fail "could not read the summary of $log (particles '$particles', steps '$steps'," \
      "remeshes '$remeshes', iterations '$iterationsPerStep', drift '$drift', split '$split')"
    continue
  fi
  read -r solverWall meshing assembly linearSolve output other <<<"$split"

  "$bin/compareFront" -case "$case" -length "$a" >"$case/log.compareFront" 2>&1 || {
    fail "compareFront failed at a/$level, see $case/log.compareFront"
    continue
  }
  scores=$(frontScores "$case/log.compareFront")
  [[ -n "$scores" ]] || {
    fail "could not read the front error from $case/log.compareFront"
    continue
  }
  read -r rawError delay delayedError <<<"$scores"
  /usr/bin/python3 "$repo/tutorials/damBreak/plotFront.py" "$case" >"$case/log.plotFront" 2>&1 ||
    echo "run.sh: warning: plotFront.py failed at a/$level, see $case/log.plotFront" >&2

  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' \
    "$level" "$spacing" "$particles" "$steps" "$remeshes" "$iterationsPerStep" "$wall" \
    "$solverWall" "$meshing" "$assembly" "$linearSolve" "$output" "$other" "$drift" \
    "$rawError" "$delay" "$delayedError" >>"$data"
done

# The Markdown table (also printed when a run failed: the rows that did run).
table="$work/table.md"
awk -F'\t' '
  BEGIN {
    print "| spacing | particles | steps | remeshes | iter/step | wall [s] | meshing [s] | assembly [s] | linear solve [s] | output [s] | other [s] | max dV/V0 | front error raw | front error delayed | dT |"
    print "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  }
  {
    printf "| a/%s (%s m) | %s | %s | %s (%.0f%%) | %s | %.3f | %s | %s | %s | %s | %s | %.2f%% | %s%% | %s%% | %s |\n",
      $1, $2, $3, $4, $5, ($4 > 0 ? 100 * $5 / $4 : 0), $6, $7, $9, $10, $11, $12, $13, 100 * $14, $15, $17, $16
  }' "$data" >"$table"
echo
cat "$table"

if ((${#failures[@]})); then
  echo
  printf 'FAILED: %s\n' "${failures[@]}"
  echo "run.sh: not all runs succeeded; results.md, the plot and README.md are unchanged" \
    "(the cases are in $work)" >&2
  trap - EXIT
  exit 1
fi

# Targets (README.md): a/8 <= 0.25 s and a/16 <= 1 s of wall time; at a/16 a front error
# after the delay <= 3% and a volume drift <= 0.5%.
targets=$(awk -F'\t' '
  function verdict(ok) { return ok ? "met" : "**not met**" }
  $1 == 8  { printf "- a/8 wall time %.3f s (target <= 0.25 s): %s\n", $7, verdict($7 <= 0.25) }
  $1 == 16 { printf "- a/16 wall time %.3f s (target <= 1 s): %s\n", $7, verdict($7 <= 1)
             printf "- a/16 front error after the delay %s%% (target <= 3%%): %s\n", $17, verdict($17 <= 3)
             printf "- a/16 max volume drift %.2f%% (target <= 0.5%%): %s\n", 100 * $14, verdict($14 <= 0.005) }
  ' "$data")

cpu=$(sed -En 's/^model name[[:space:]]*: (.*)/\1/p' /proc/cpuinfo | head -n 1)
commit=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [[ -n "$(git -C "$repo" status --porcelain 2>/dev/null | head -n 1)" ]]; then commit="$commit (with uncommitted changes)"; fi
command="benchmarks/damBreak/run.sh${*:+ $*}"
results="$here/results.md"
{
  echo "# damBreak benchmark: results"
  echo
  echo "Written by \`$command\` on $(date '+%Y-%m-%d %H:%M %Z'); see README.md for what the"
  echo "columns mean."
  echo
  echo "- machine: $(nproc) cores (nproc), CPU: ${cpu:-unknown} (/proc/cpuinfo)"
  echo "- host speed: a fixed awk loop (1e7 additions) took $hostBefore s before the runs and" \
    "$(hostCheck) s after (0.16-0.17 s on a quiet host; wall times scale with it)"
  echo "- source: commit $commit; applications: $bin"
  echo "- case: tutorials/damBreak to t = $endTime s (T = 3.7), a = $a m"
  echo
  cat "$table"
  echo
  echo "Targets:"
  echo
  echo "$targets"
  echo
  echo "![front error against wall time](frontErrorVsWallTime.png)"
} >"$results.tmp-$$"
mv -f "$results.tmp-$$" "$results"

MPLBACKEND=Agg /usr/bin/python3 - "$data" "$here/frontErrorVsWallTime.png" <<'EOF'
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

rows = np.loadtxt(sys.argv[1], ndmin=2, delimiter="\t")
level, wall, raw, delayed = rows[:, 0], rows[:, 6], rows[:, 14], rows[:, 16]
fig, ax = plt.subplots(figsize=(7.5, 5))
ax.semilogx(wall, delayed, "o-", color="tab:red", label="after the best delay dT")
ax.semilogx(wall, raw, "s--", color="tab:blue", mfc="none", label="raw (no delay)")
for n, w, e in zip(level, wall, delayed):
    ax.annotate(f"a/{n:.0f}", (w, e), textcoords="offset points", xytext=(6, 6))
ax.axhline(3.0, color="0.4", lw=0.8, ls=":", label="target at a/16: 3%")
# The published PFEM code of README.md (same ingredients, remesh every step), on this
# machine: wall time only, its front error was not measured here.
for seconds, name in ((2.3, "a/8"), (17.0, "a/16")):
    ax.axvline(seconds, color="0.6", lw=0.8, ls="--")
    ax.text(seconds, 0.25, f"reference code {name}: {seconds:g} s ", rotation=90,
            va="bottom", ha="right", fontsize=8, color="0.4", transform=ax.get_xaxis_transform())
ax.set_xlabel("wall time of the whole solver process to t = 0.2 s [s]")
ax.set_ylabel("front error (relative RMS of Z = x/a) [%]")
ax.set_title("damBreak against Martin & Moyce (1952): error against wall time")
ax.set_ylim(bottom=0)
ax.grid(True, which="both", lw=0.4, alpha=0.6)
ax.legend(loc="center left", fontsize=9)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
EOF

# README.md's Results section: the table between the two markers.
readme="$here/README.md"
if [[ -f "$readme" ]] && grep -q '<!-- results:begin -->' "$readme" &&
  grep -q '<!-- results:end -->' "$readme"; then
  awk -v results="$results" '
    /<!-- results:begin -->/ {
      print
      while ((getline line < results) > 0) if (line !~ /^# /) print line
      print ""
      skip = 1
      next
    }
    /<!-- results:end -->/ { skip = 0 }
    !skip' "$readme" >"$readme.tmp-$$"
  mv -f "$readme.tmp-$$" "$readme"
fi
echo
echo "wrote $results, $here/frontErrorVsWallTime.png and README.md's Results section"
