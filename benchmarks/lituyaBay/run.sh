#!/usr/bin/env bash
# Lituya Bay benchmark (issue 11, item 4): tutorials/lituyaBay at three particle spacings
# (default 16, 11.3 and 8 m; each a factor sqrt(2) finer), to t = 45 s, one run at a time
# (the machine is shared). For each: particles, steps, retries, nonlinear iterations per
# step, remeshes, particles that left the domain, the solver's wall time and its split, and
# the reported quantities of plotLituyaBay.py (the wave at the 600 m and 885 m gauges, the
# water's run-up on the headland and its time, the landslide's highest point there, the
# volume drift per material). Writes results.tsv, results.md and lituyaBay.png next to this
# script (with -quick: 32 and 22.6 m, into the temporary folder, and prints results.md).
# The applications come from ${PFEM_BIN_DIR:-<repo>/build/bin}.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=${PFEM_BIN_DIR:-$repo/build/bin}
python=/usr/bin/python3

usage() {
  cat <<USAGE
Usage: benchmarks/lituyaBay/run.sh [-quick] [-keep] [-spacings "S1 S2 ..."] [-help]

  -quick     spacings 32 and 22.6 m only (about a minute); results into the temporary folder
  -keep      keep the temporary case folders (their path is printed)
  -spacings  the particle spacings [m] to run, coarsest first (default "16 11.3 8")
  -help      print this and exit

Applications from \${PFEM_BIN_DIR:-<repo>/build/bin} (now: $bin).
USAGE
}

quick=no
keep=no
spacings=(16 11.3 8)
while (($#)); do
  case "$1" in
    -quick | --quick) quick=yes; spacings=(32 22.6) ;;
    -keep | --keep) keep=yes ;;
    -spacings | --spacings)
      [[ $# -ge 2 ]] || { echo "run.sh: -spacings needs a list" >&2; exit 1; }
      read -r -a spacings <<<"$2"
      shift
      ;;
    -help | --help | -h) usage; exit 0 ;;
    *) echo "run.sh: unknown option '$1'" >&2; usage >&2; exit 1 ;;
  esac
  shift
done

. "$here/../BenchmarkFunctions"
requireApplications "$bin" blockPfemMesh pfemFoamLikeSolver

makeWorkFolder lituyaBay "$keep"
out=$here
[[ "$quick" == yes ]] && out=$work


data=$out/results.tsv
printf 'spacing\tparticles\tsteps\tretries\titerPerStep\tremeshes\tleftDomain\tsolverWall\tlinearSolve\tassembly\tmeshing\telapsed\tuserCPU\tstatus\teta600\tt600\teta885\tt885\trunup\ttRunup\tslideTop\tdriftWater\tdriftSlide\n' >"$data"
failed=0
for spacing in "${spacings[@]}"; do
  c=$work/lituyaBay-$spacing
  mkdir -p "$c"
  cp -r "$repo/tutorials/lituyaBay/system" "$repo/tutorials/lituyaBay/constant" "$repo/tutorials/lituyaBay/plotLituyaBay.py" "$c/"
  sed -E -i "0,/^spacing[[:space:]]+[^;]*;/s//spacing     $spacing;/" "$c/system/blockPfemMeshDict"
  "$bin/blockPfemMesh" -case "$c" >"$c/log.blockPfemMesh" 2>&1
  particles=$(firstMatch "$c/log.blockPfemMesh" '^Nodes: [0-9]+ \([0-9]+ wall nodes, ([0-9]+) particles\).*')
  echo "  spacing $spacing m: $particles particles, $c" >&2
  status=0
  log=$c/log.pfemFoamLikeSolver
  /usr/bin/time -f '%e %U' -o "$c/time.txt" "$bin/pfemFoamLikeSolver" -case "$c" >"$log" 2>&1 || status=$?
  read -r elapsed user < <(tail -n 1 "$c/time.txt")
  if ((status != 0)); then
    echo "run.sh: spacing $spacing: solver exit status $status, see $log" >&2
    tail -n 3 "$log" >&2
    printf '%s\t%s\t%s\t-\t-\t-\t-\t-\t-\t-\t-\t%s\t%s\tfailed(%s)\n' "$spacing" "$particles" \
      "$(grep -c '^Time = ' "$log" || true)" "$elapsed" "$user" "$status" >>"$data"
    failed=1
    continue
  fi
  steps=$(firstMatch "$log" '^End of run at t = .* after ([0-9]+) steps.*')
  retries=$(firstMatch "$log" '^End of run at t = .* after [0-9]+ steps \(([0-9]+) step retr.*')
  iterations=$(firstMatch "$log" '^ +nonlinear iterations +[0-9]+ \(([0-9.]+) per step\).*')
  remeshes=$(firstMatch "$log" '^ +remeshes +([0-9]+) .*')
  left=$(firstMatch "$log" '^ +particles removed +[0-9]+ \(([0-9]+) left the domain.*')
  read -r solverWall meshing assembly linearSolve < <(sed -En 's/^ +wall time ([0-9.]+) s: meshing ([0-9.]+), assembly ([0-9.]+), linear solve ([0-9.]+),.*/\1 \2 \3 \4/p' "$log" | head -n 1)
  (cd "$c" && $python plotLituyaBay.py . >log.plot 2>&1) || { echo "run.sh: plotLituyaBay.py failed in $c" >&2; failed=1; }
  p=$c/log.plot
  eta600=$(firstMatch "$p" '^gauge x = 600 m: highest (-?[0-9.]+) m at t = ([0-9.]+) s.*')
  t600=$(sed -En 's/^gauge x = 600 m: highest -?[0-9.]+ m at t = ([0-9.]+) s.*/\1/p' "$p" | head -n 1)
  eta885=$(firstMatch "$p" '^gauge x = 885 m: highest (-?[0-9.]+) m.*')
  t885=$(sed -En 's/^gauge x = 885 m: highest -?[0-9.]+ m at t = ([0-9.]+) s.*/\1/p' "$p" | head -n 1)
  runup=$(firstMatch "$p" '^water run-up on the headland: ([0-9.]+) m.*')
  tRunup=$(sed -En 's/^water run-up on the headland: [0-9.]+ m at t = ([0-9.]+) s.*/\1/p' "$p" | head -n 1)
  slideTop=$(firstMatch "$p" "^landslide's highest point on the headland: ([0-9.]+|none) .*")
  driftWater=$(firstMatch "$p" '^volume drift of water: .*largest ([-+0-9.]+%).*')
  driftSlide=$(firstMatch "$p" '^volume drift of landslide: .*largest ([-+0-9.]+%).*')
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\tok\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' \
    "$spacing" "$particles" "$steps" "${retries:-0}" "$iterations" "$remeshes" "${left:-0}" \
    "$solverWall" "$linearSolve" "$assembly" "$meshing" "$elapsed" "$user" \
    "${eta600:--}" "${t600:--}" "${eta885:--}" "${t885:--}" "${runup:--}" "${tRunup:--}" \
    "${slideTop:--}" "${driftWater:--}" "${driftSlide:--}" >>"$data"
done

$python "$here/tables.py" "$data" "$out/results.md" "$out/lituyaBay.png"
[[ "$quick" == yes ]] && cat "$out/results.md"
exit "$failed"
