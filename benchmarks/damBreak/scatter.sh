#!/usr/bin/env bash
# How much the damBreak scores move under changes that should not matter (README.md,
# "Scatter"). The dam break is chaotic at the scale of the particles: spray leaves and
# rejoins the surge, and which remesh catches it decides where the front is for a while.
# This runs tutorials/damBreak at one spacing (a/16 unless given) with the tutorial's
# settings and with small changes of maxCo, alpha and the first time step, and prints the front
# error after the delay and the max volume drift of each run, and their range.
#   benchmarks/damBreak/scatter.sh [spacing divisor, default 16]
# The applications come from ${PFEM_BIN_DIR:-<repo>/build/bin}; writes scatter.md here.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=${PFEM_BIN_DIR:-$repo/build/bin}
a=0.05715
level=${1:-16}
[[ "$level" =~ ^[1-9][0-9]*$ ]] || { echo "scatter.sh: the spacing divisor must be a whole number" >&2; exit 1; }
for application in blockPfemMesh pfemFoamLikeSolver compareFront; do
  [[ -x "$bin/$application" ]] || { echo "scatter.sh: no $bin/$application" >&2; exit 1; }
done
# setEntry, copyDamBreakCase, maxDrift, frontScores.
. "$here/damBreakCase.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/pfemBench-scatter.XXXXXX")
trap 'rm -rf -- "$work"' EXIT
spacing=$(awk -v a="$a" -v n="$level" 'BEGIN { printf "%.10g", a / n }')

# Each variant: a label and the line(s) appended to system/pfemSolution, or a controlDict
# entry to replace (key=value).
variants=(
  "the tutorial|"
  "maxCo 0.45|controlDict:maxCo=0.45"
  "maxCo 0.55|controlDict:maxCo=0.55"
  "alpha 1.25|pfemSolution:alpha=1.25"
  "alpha 1.35|pfemSolution:alpha=1.35"
  "first deltaT 0.0008|controlDict:deltaT=0.0008"
  "first deltaT 0.0012|controlDict:deltaT=0.0012"
)

table="$work/table.md"
{
  echo "| a/$level, changed | front error after the delay | dT | max volume drift | steps | wall [s] |"
  echo "|---|---:|---:|---:|---:|---:|"
} >"$table"
scores="$work/scores.txt"
: >"$scores"
for variant in "${variants[@]}"; do
  label=${variant%%|*}
  change=${variant#*|}
  case="$work/case"
  rm -rf "$case"
  copyDamBreakCase "$repo" "$case"
  setEntry "$case/system/blockPfemMeshDict" spacing "$spacing"
  case "$change" in
    "") ;;
    append:*) printf '%s\n' "${change#append:}" >>"$case/system/pfemSolution" ;;
    *:*=*)
      file=${change%%:*}
      entry=${change#*:}
      setEntry "$case/system/$file" "${entry%%=*}" "${entry#*=}" || exit 1
      ;;
  esac
  "$bin/blockPfemMesh" -case "$case" >"$case/log.blockPfemMesh" 2>&1 ||
    { echo "scatter.sh: blockPfemMesh failed ($label)" >&2; exit 1; }
  start=$(date +%s.%N)
  "$bin/pfemFoamLikeSolver" -case "$case" >"$case/log.solver" 2>&1 ||
    { echo "scatter.sh: the solver failed ($label):" >&2; tail -n 3 "$case/log.solver" >&2; exit 1; }
  end=$(date +%s.%N)
  "$bin/compareFront" -case "$case" -length "$a" >"$case/log.compareFront" 2>&1
  read -r _ delay error < <(frontScores "$case/log.compareFront")
  drift=$(maxDrift "$case/log.solver")
  steps=$(sed -En 's/^End of run at t = .* after ([0-9]+) steps.*/\1/p' "$case/log.solver")
  wall=$(awk -v s="$start" -v e="$end" 'BEGIN { printf "%.2f", e - s }')
  printf '| %s | %s%% | %s | %.2f%% | %s | %s |\n' "$label" "$error" "$delay" \
    "$(awk -v d="$drift" 'BEGIN { print 100 * d }')" "$steps" "$wall" >>"$table"
  echo "$error $drift" >>"$scores"
  echo "scatter.sh: $label: front $error%, drift $drift" >&2
done
summary=$(awk '{ e[NR] = $1; d[NR] = 100 * $2; se += $1; sd += 100 * $2 }
  END {
    emin = emax = e[1]; dmin = dmax = d[1]
    for (i = 2; i <= NR; ++i) {
      if (e[i] < emin) emin = e[i]; if (e[i] > emax) emax = e[i]
      if (d[i] < dmin) dmin = d[i]; if (d[i] > dmax) dmax = d[i]
    }
    printf "front error after the delay: mean %.2f%%, range %.2f-%.2f%%; max volume drift: mean %.2f%%, range %.2f-%.2f%% (%d runs)", se / NR, emin, emax, sd / NR, dmin, dmax, NR
  }' "$scores")
commit=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)
{
  echo "# damBreak: scatter of the scores under small changes"
  echo
  echo "Written by \`benchmarks/damBreak/scatter.sh $level\` on $(date '+%Y-%m-%d %H:%M %Z'),"
  echo "commit $commit; see README.md (\"Scatter\")."
  echo
  cat "$table"
  echo
  echo "$summary"
} >"$here/scatter.md"
cat "$table"
echo
echo "$summary"
echo "wrote $here/scatter.md"
