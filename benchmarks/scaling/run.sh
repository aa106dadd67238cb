#!/usr/bin/env bash
# Scaling benchmark (issue 13): how the cost of a step grows with the node count. Runs
# tutorials/damBreak at a/16 ... a/128 to a short common end time (0.03 s: a/128 to 0.2 s
# would take the better part of an hour here) and a/64 to t = 0.2 s, and
# tutorials/submergedLandslide/sliding at spacings 0.04, 0.02, 0.01 m to t = 0.15 s, one run
# at a time (the machine is shared). For each run: the nodes at the start and the end, the
# particles added and merged, steps, nonlinear iterations and factorizations per step, the
# time per step split into meshing, assembly, linear solve (analysis, factorization,
# solves: the summary's "linear solve split") and the rest, and the whole process's peak
# resident memory (/usr/bin/time -v). Writes results.tsv, results.md and scaling.png next
# to this script (with -quick: two small damBreak runs and the coarsest landslide, into the
# temporary folder, and prints results.md). See README.md.
# The applications come from ${PFEM_BIN_DIR:-<repo>/build/bin}.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=${PFEM_BIN_DIR:-$repo/build/bin}
python=/usr/bin/python3
a=0.05715

# Each run: "case level endTime", level a divisor of a (damBreak) or a spacing in m
# (landslide, the submergedLandslide/sliding case).
# The short series first (the exponents), a/64 to 0.2 s (the 30 s target) last. a/16 and
# a/32 to 0.2 s are benchmarks/damBreak's.
runs=(
  "damBreak 16 0.03" "damBreak 32 0.03" "damBreak 64 0.03" "damBreak 128 0.03"
  "landslide 0.04 0.15" "landslide 0.02 0.15" "landslide 0.01 0.15"
  "damBreak 64 0.2"
)

usage() {
  cat <<USAGE
Usage: benchmarks/scaling/run.sh [-quick] [-keep] [-runs "CASE LEVEL END;..."] [-repeat N] [-linear SOLVER] [-help]

  -quick  damBreak a/16 and a/32 to 0.03 s, the landslide at 0.04 m to 0.05 s (seconds);
          results into the temporary folder
  -keep   keep the temporary case folders (their path is printed)
  -runs   the runs, separated by ';', each "damBreak N END" (spacing a/N) or
          "landslide SPACING END" (default: $(printf '%s; ' "${runs[@]}"))
  -repeat N  run each case N times (one after the other, each in its own folder); the
          tables take the repetition with the shortest elapsed time (default 1)
  -linear SOLVER  add linear { solver SOLVER; } to each case (default: none, the solver's
          own default choice, which its log's second line names)
  -help   print this and exit

Applications from \${PFEM_BIN_DIR:-<repo>/build/bin} (now: $bin).
USAGE
}

quick=no
keep=no
linear=
repeat=1
while (($#)); do
  case "$1" in
    -quick | --quick) quick=yes; runs=("damBreak 16 0.03" "damBreak 32 0.03" "landslide 0.04 0.05") ;;
    -keep | --keep) keep=yes ;;
    -runs | --runs)
      [[ $# -ge 2 ]] || { echo "run.sh: -runs needs a list" >&2; exit 1; }
      IFS=';' read -r -a runs <<<"$2"
      shift
      ;;
    -repeat | --repeat)
      [[ $# -ge 2 && "$2" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: -repeat needs a positive count" >&2; exit 1; }
      repeat=$2
      shift
      ;;
    -linear | --linear)
      [[ $# -ge 2 ]] || { echo "run.sh: -linear needs a solver name" >&2; exit 1; }
      linear=$2
      shift
      ;;
    -help | --help | -h) usage; exit 0 ;;
    *) echo "run.sh: unknown option '$1'" >&2; usage >&2; exit 1 ;;
  esac
  shift
done

. "$here/../BenchmarkFunctions"
requireApplications "$bin" blockPfemMesh pfemFoamLikeSolver

makeWorkFolder scaling "$keep"
out=$here
[[ "$quick" == yes ]] && out=$work


# The solver runs at niceness 10 (the machine is shared), not more: a run.sh started under
# `nice` would otherwise put it at 19, where the other niced jobs starve it of the CPU.
niceBy=$(($(nice) < 10 ? 10 - $(nice) : 0))

# How fast the host is now (the machine is shared): a fixed awk loop, shortest of 3.
hostSpeed() {
  local best=
  for _ in 1 2 3; do
    local s
    s=$({ /usr/bin/time -f %e awk 'BEGIN { s = 0; for (i = 0; i < 1e7; ++i) s += i }' >/dev/null; } 2>&1)
    [[ -z "$best" ]] || awk -v s="$s" -v b="$best" 'BEGIN { exit !(s < b) }' && best=$s
  done
  echo "$best"
}

data=$out/results.tsv
{
  echo "# host: $(nproc) cores; awk loop before the runs $(hostSpeed) s; load $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "# source: $(git -C "$repo" describe --always --dirty 2>/dev/null || echo unknown); applications: $bin; $(date -u '+%Y-%m-%d %H:%M UTC')"
  printf 'case\tlevel\tendTime\tnodesStart\tparticlesStart\tnodesEnd\tadded\tmerged\tremoved\tsteps\tretries\titerPerStep\tfactorizations\tremeshes\twall\tmeshing\tassembly\tlinearSolve\tanalysis\tfactorization\tsolves\toutput\telapsed\tuser\tmaxRssKiB\tstatus\n'
} >"$data"
failed=0
for run in "${runs[@]}"; do
read -r kind level endTime <<<"$run"
for ((rep = 1; rep <= repeat; ++rep)); do
  c=$work/$kind-$level-$endTime
  ((repeat == 1)) || c=$c-run$rep
  mkdir -p "$c"
  case "$kind" in
    damBreak)
      cp -r "$repo/tutorials/damBreak/system" "$repo/tutorials/damBreak/constant" "$c/"
      spacing=$(awk -v a=$a -v n="$level" 'BEGIN { printf "%.9g", a / n }')
      ;;
    landslide)
      cp -r "$repo/tutorials/submergedLandslide/sliding/system" \
        "$repo/tutorials/submergedLandslide/sliding/constant" "$c/"
      spacing=$level
      ;;
    *) echo "run.sh: unknown case '$kind' (damBreak or landslide)" >&2; exit 1 ;;
  esac
  setEntry "$c/system/blockPfemMeshDict" spacing "$spacing"
  setEntry "$c/system/controlDict" endTime "$endTime"
  # One time folder at the end: the writing is not what is measured.
  setEntry "$c/system/controlDict" writeInterval "$endTime"
  [[ -z "$linear" ]] || printf 'linear { solver %s; }\n' "$linear" >>"$c/system/pfemSolution"
  "$bin/blockPfemMesh" -case "$c" >"$c/log.blockPfemMesh" 2>&1
  nodesStart=$(firstMatch "$c/log.blockPfemMesh" '^Nodes: ([0-9]+) .*')
  particles=$(firstMatch "$c/log.blockPfemMesh" '^Nodes: [0-9]+ \([0-9]+ wall nodes, ([0-9]+) particles\).*')
  echo "  $kind $level to t = $endTime s: $nodesStart nodes, $c" >&2
  log=$c/log.pfemFoamLikeSolver
  status=0
  nice -n "$niceBy" /usr/bin/time -v -o "$c/time.txt" "$bin/pfemFoamLikeSolver" -case "$c" >"$log" 2>&1 || status=$?
  elapsed=$(sed -En 's/^\s*Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (.*)/\1/p' "$c/time.txt" |
    awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = 60 * s + $i; print s }')
  user=$(firstMatch "$c/time.txt" '^\s*User time \(seconds\): ([0-9.]+)')
  rss=$(firstMatch "$c/time.txt" '^\s*Maximum resident set size \(kbytes\): ([0-9]+)')
  if ((status != 0)); then
    echo "run.sh: $kind $level: solver exit status $status, see $log" >&2
    tail -n 3 "$log" >&2
    printf '%s\t%s\t%s\t%s\t%s\t-\t-\t-\t-\t%s\t-\t-\t-\t-\t-\t-\t-\t-\t-\t-\t-\t-\t%s\t%s\t%s\tfailed(%s)\n' \
      "$kind" "$level" "$endTime" "$nodesStart" "$particles" "$(grep -c '^Time = ' "$log" || true)" \
      "$elapsed" "$user" "$rss" "$status" >>"$data"
    failed=1
    continue
  fi
  steps=$(firstMatch "$log" '^End of run at t = .* after ([0-9]+) steps.*')
  retries=$(firstMatch "$log" '^End of run at t = .* after [0-9]+ steps \(([0-9]+) step retr.*')
  iterations=$(firstMatch "$log" '^ +nonlinear iterations +[0-9]+ \(([0-9.]+) per step\).*')
  factorizations=$(firstMatch "$log" '^ +nonlinear iterations .*matrix factorizations ([0-9]+).*')
  remeshes=$(firstMatch "$log" '^ +remeshes +([0-9]+) .*')
  read -r removed merged added nodesEnd < <(sed -En 's/^ +particles removed +([0-9]+) .*merged ([0-9]+), added ([0-9]+), .*; ([0-9]+) nodes at the end.*/\1 \2 \3 \4/p' "$log" | head -n 1)
  read -r wall meshing assembly linearSolve output < <(sed -En 's/^ +wall time ([0-9.]+) s: meshing ([0-9.]+), assembly ([0-9.]+), linear solve ([0-9.]+), output ([0-9.]+),.*/\1 \2 \3 \4 \5/p' "$log" | head -n 1)
  # The split of the linear solve; a solver built before it was added prints none.
  read -r analysis factorization solves < <(sed -En 's/^ +linear solve split [0-9.]+ s: analysis ([0-9.]+) \([0-9]+\), factorization ([0-9.]+) \([0-9]+\), solves ([0-9.]+) .*/\1 \2 \3/p' "$log" | head -n 1) || true
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\tok\n' \
    "$kind" "$level" "$endTime" "$nodesStart" "$particles" "$nodesEnd" "$added" "$merged" "$removed" \
    "$steps" "${retries:-0}" "$iterations" "$factorizations" "$remeshes" "$wall" "$meshing" \
    "$assembly" "$linearSolve" "${analysis:--}" "${factorization:--}" "${solves:--}" "$output" \
    "$elapsed" "$user" "$rss" >>"$data"
done
done
echo "# awk loop after the runs $(hostSpeed) s; load $(cut -d' ' -f1-3 /proc/loadavg)" >>"$data"

$python "$here/tables.py" "$data" "$out/results.md" "$out/scaling.png"
[[ "$quick" == yes ]] && cat "$out/results.md"
exit "$failed"
