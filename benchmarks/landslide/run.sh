#!/usr/bin/env bash
# Landslide benchmark (issue 9, item 10): the cost and accuracy of the nonlinear
# (BinghamMohrCoulomb) steps. See README.md.
#
#  1. tutorials/mohrCoulombFilm at spacings h/5, h/10, h/20 (h = 0.1 m), t = 0.5 s:
#     particles, steps, iterations per step, factorizations, wall and CPU time, and the largest
#     difference from the analytic profile (plotMohrCoulombFilm.py).
#  2. The same film with the material switched to a Newtonian of the same mu (water step cost
#     at the same particle count): seconds per step and factorizations per step; and that
#     water with `refactorize everyIteration` (a factorization per iteration, as the
#     nonlinear law forces).
#  3. tutorials/inclinedPlaneSlip (noSlip and slip runs) at H/10, H/15, H/20, t = 0.5 s, with
#     the slip-law check of plotInclinedPlaneSlip.py (mean and worst write).
#  4. Iterations per step against n (1e2, 1e3, 1e4): the film at h/10 to t = 0.2 s and the
#     slip run at H/10 to t = 0.5 s.
#  5. Iterations per step against andersonDepth (0 = `solver fixedPoint`, no acceleration; 1, 2,
#     3 (the default), 5, 8) for the film at h/10, n = 1e3, to t = 0.2 s.
#
# One case at a time (the machine is shared). Writes results.md and landslide.png next to this
# script when every run succeeded (with -quick: into the temporary folder, and prints it).
# The applications come from ${PFEM_BIN_DIR:-<repo>/build/bin}.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=${PFEM_BIN_DIR:-$repo/build/bin}
python=/usr/bin/python3

usage() {
  cat <<EOF
Usage: benchmarks/landslide/run.sh [-quick] [-keep] [-help]

  -quick  film h/5 and h/10, inclinedPlaneSlip H/10, n sweep, andersonDepth 0 1 3 8 only
          (about a minute); writes results.md into the temporary folder and prints it
  -keep   keep the temporary case folders (their path is printed)
  -help   print this and exit

Applications from \${PFEM_BIN_DIR:-<repo>/build/bin} (now: $bin).
EOF
}

quick=no
keep=no
for argument in "$@"; do
  case "$argument" in
    -quick | --quick) quick=yes ;;
    -keep | --keep) keep=yes ;;
    -help | --help | -h) usage; exit 0 ;;
    *) echo "run.sh: unknown option '$argument'" >&2; usage >&2; exit 1 ;;
  esac
done

filmLevels=(5 10 20)
slipLevels=(10 15 20)
depths=(0 1 2 3 5 8)
if [[ "$quick" == yes ]]; then
  filmLevels=(5 10)
  slipLevels=(10)
  depths=(0 1 3 8)
fi
nValues=(1e2 1e3 1e4)
sweepEndTime=0.2

. "$here/../BenchmarkFunctions"
requireApplications "$bin" blockPfemMesh pfemFoamLikeSolver

makeWorkFolder landslide "$keep"


# Sets KEY VALUE inside the `nonlinear { }` block of system/pfemSolution of CASE (adds it
# before the block's closing brace when it is not there).
setNonlinear() {
  local file=$1/system/pfemSolution key=$2 value=$3
  awk -v key="$key" -v value="$value" '
    /^nonlinear/ { inside = 1 }
    inside && $1 == key { sub(/[^ \t;]+;/, value ";"); done = 1 }
    inside && /^}/ { if (!done) print "    " key "  " value ";"; inside = 0 }
    { print }' "$file" >"$file.tmp" && mv "$file.tmp" "$file"
}

copyCase() {  # TUTORIAL DIR: the inputs only
  mkdir -p "$2"
  cp -r "$repo/tutorials/$1/system" "$repo/tutorials/$1/constant" "$2/"
  cp "$repo/tutorials/$1"/*.py "$2/" 2>/dev/null || true
}


failures=()
fail() {
  echo "run.sh: $*" >&2
  failures+=("$*")
}

data="$work/results.tsv"
: >"$data"

# Runs the solver in CASE and appends one row to $data:
#   group label particles steps retries iterPerStep factorizations solverWall linearSolve
#   assembly meshing elapsed userCPU status error1 error2
# (error1/error2 filled by the caller through the globals err1/err2.)
err1=-
err2=-
runSolver() {
  local group=$1 label=$2 case=$3 meshCase=${4:-$3}
  local log=$case/log.pfemFoamLikeSolver status=0
  local particles
  particles=$(firstMatch "$meshCase/log.blockPfemMesh" '^Nodes: [0-9]+ \([0-9]+ wall nodes, ([0-9]+) particles\).*')
  echo "  $group $label: $case" >&2
  /usr/bin/time -f '%e %U' -o "$case/time.txt" \
    "$bin/pfemFoamLikeSolver" -case "$case" >"$log" 2>&1 || status=$?
  local elapsed user steps retries iterations factorizations split
  read -r elapsed user < <(tail -n 1 "$case/time.txt")
  steps=$(firstMatch "$log" '^End of run at t = .* after ([0-9]+) steps.*')
  retries=$(firstMatch "$log" '^End of run at t = .* after [0-9]+ steps \(([0-9]+) step retr.*')
  iterations=$(firstMatch "$log" '^ +nonlinear iterations +[0-9]+ \(([0-9.]+) per step\).*')
  factorizations=$(firstMatch "$log" '^ +nonlinear iterations .*matrix factorizations ([0-9]+).*')
  split=$(sed -En 's/^ +wall time ([0-9.]+) s: meshing ([0-9.]+), assembly ([0-9.]+), linear solve ([0-9.]+),.*/\1 \4 \3 \2/p' "$log" | head -n 1)
  if ((status != 0)) || [[ -z "$steps" || -z "$split" ]]; then
    fail "$group $label: solver exit status $status or no summary, see $log"
    tail -n 3 "$log" >&2
    # The steps it did take, from the progress lines.
    steps=$(grep -c '^Time = ' "$log" || true)
    printf '%s\t%s\t%s\t%s\t-\t-\t-\t-\t-\t-\t-\t%s\t%s\tfailed(%s)\t-\t-\n' \
      "$group" "$label" "${particles:--}" "$steps" "$elapsed" "$user" "$status" >>"$data"
    return 1
  fi
  local solverWall linearSolve assembly meshing
  read -r solverWall linearSolve assembly meshing <<<"$split"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\tok\t%s\t%s\n' \
    "$group" "$label" "${particles:--}" "$steps" "${retries:-0}" "$iterations" \
    "$factorizations" "$solverWall" "$linearSolve" "$assembly" "$meshing" "$elapsed" "$user" \
    "$err1" "$err2" >>"$data"
  err1=-
  err2=-
}

# The film at spacing h/LEVEL in DIR, with optional Newtonian material.
filmCase() {
  local dir=$1 level=$2 endTime=$3 material=$4
  copyCase mohrCoulombFilm "$dir"
  setEntry "$dir/system/blockPfemMeshDict" spacing "$(awk -v n="$level" 'BEGIN { printf "%.14g", 0.1 / n }')"
  setEntry "$dir/system/controlDict" endTime "$endTime"
  if [[ "$material" == Newtonian ]]; then
    local tp=$dir/constant/transportProperties
    setEntry "$tp" transportModel Newtonian
    sed -E -i '/^[[:space:]]*(phi|c|n)[[:space:]]/d' "$tp"
  fi
  "$bin/blockPfemMesh" -case "$dir" >"$dir/log.blockPfemMesh" 2>&1
}

filmError() {  # CASE: the largest difference in % of the analytic surface speed
  (cd "$1" && MPLBACKEND=Agg $python plotMohrCoulombFilm.py . >log.plot 2>&1) || { echo -; return; }
  sed -En 's/.*largest difference ([0-9.]+)% of it.*/\1/p' "$1/log.plot" | head -n 1
}

hostBefore=$(/usr/bin/time -f %e awk 'BEGIN { for (i = 0; i < 1e7; i++) s += i }' 2>&1)
started=$(date +%s)

echo "1-2. mohrCoulombFilm and its Newtonian twin" >&2
for level in "${filmLevels[@]}"; do
  c=$work/film-h$level
  if filmCase "$c" "$level" 0.5 granular; then
    if runSolver film "h/$level" "$c"; then :; fi
    # The error is that of the last row: fill it in.
    e=$(filmError "$c")
    awk -F'\t' -v OFS='\t' -v e="${e:--}" 'NR == n { $15 = e } { print }' n="$(wc -l <"$data")" "$data" >"$data.tmp" && mv "$data.tmp" "$data"
  else
    fail "blockPfemMesh failed for film h/$level"
  fi
  c=$work/water-h$level
  if filmCase "$c" "$level" 0.5 Newtonian; then
    runSolver water "h/$level" "$c" || true
  else
    fail "blockPfemMesh failed for water h/$level"
  fi
  # The same water with a factorization at every iteration, as the nonlinear law forces
  # (Picard): what part of the film's extra cost is the factorizations.
  c=$work/waterPicard-h$level
  if filmCase "$c" "$level" 0.5 Newtonian; then
    setNonlinear "$c" refactorize everyIteration
    runSolver waterPicard "h/$level" "$c" || true
  else
    fail "blockPfemMesh failed for waterPicard h/$level"
  fi
done

echo "3. inclinedPlaneSlip" >&2
slipCase() {  # DIR LEVEL N: meshed, cloned into DIR/noSlip and DIR/slip
  local dir=$1 level=$2 n=$3
  copyCase inclinedPlaneSlip "$dir"
  setEntry "$dir/system/blockPfemMeshDict" spacing "$(awk -v n="$level" 'BEGIN { printf "%.14g", 0.1 / n }')"
  setEntry "$dir/constant/transportProperties" n "[0 0 1 0 0 0 0] $n"
  "$bin/blockPfemMesh" -case "$dir" >"$dir/log.blockPfemMesh" 2>&1 || return 1
  for run in noSlip slip; do
    mkdir -p "$dir/$run"
    cp -r "$dir/system" "$dir/constant" "$dir/0" "$dir/$run/"
  done
  cat >"$dir/noSlip/constant/wallConditions" <<'END'
FoamFile
{
    format      ascii;
    class       dictionary;
    object      wallConditions;
}

bed
{
    type    noSlip;
}
END
}
for level in "${slipLevels[@]}"; do
  c=$work/slip-H$level
  slipCase "$c" "$level" 100 || { fail "blockPfemMesh failed for inclinedPlaneSlip H/$level"; continue; }
  runSolver noSlip "H/$level" "$c/noSlip" "$c" || true
  runSolver slip "H/$level" "$c/slip" "$c" || continue
  # "  mean over N writes: u_b ..., beta (tau_nt - tau0) ... m/s, difference +0.05%; worst single write 2.28%"
  (cd "$c" && MPLBACKEND=Agg $python plotInclinedPlaneSlip.py . >log.plot 2>&1) || true
  mean=$(sed -En 's/^ +mean over .*difference ([-+]?[0-9.]+)%; worst single write ([0-9.]+)%.*/\1 \2/p' "$c/log.plot" | head -n 1)
  if [[ -n "$mean" ]]; then
    read -r m w <<<"$mean"
    awk -F'\t' -v OFS='\t' -v m="$m" -v w="$w" 'NR == n { $15 = m; $16 = w } { print }' n="$(wc -l <"$data")" "$data" >"$data.tmp" && mv "$data.tmp" "$data"
  else
    echo "run.sh: warning: could not read the slip-law check of $c/log.plot" >&2
  fi
done

echo "4. iterations against n" >&2
for n in "${nValues[@]}"; do
  c=$work/nFilm-$n
  filmCase "$c" 10 "$sweepEndTime" granular || { fail "blockPfemMesh failed (n $n)"; continue; }
  setEntry "$c/constant/transportProperties" n "[0 0 1 0 0 0 0] $n"
  runSolver nFilm "$n" "$c" || true
done
for n in "${nValues[@]}"; do
  c=$work/nSlip-$n
  slipCase "$c" 10 "$n" || { fail "blockPfemMesh failed (slip n $n)"; continue; }
  runSolver nSlip "$n" "$c/slip" "$c" || true
done

echo "5. iterations against andersonDepth" >&2
for depth in "${depths[@]}"; do
  c=$work/depth-$depth
  filmCase "$c" 10 "$sweepEndTime" granular || { fail "blockPfemMesh failed (depth $depth)"; continue; }
  setEntry "$c/constant/transportProperties" n "[0 0 1 0 0 0 0] 1e3"
  if ((depth == 0)); then  # no Anderson acceleration: KINSOL's plain fixed point
    setNonlinear "$c" solver fixedPoint
  else
    setNonlinear "$c" andersonDepth "$depth"
  fi
  runSolver depth "$depth" "$c" || true
done
finished=$(date +%s)
hostAfter=$(/usr/bin/time -f %e awk 'BEGIN { for (i = 0; i < 1e7; i++) s += i }' 2>&1)

if [[ "$quick" == yes ]]; then out=$work; else out=$here; fi
cpu=$(sed -En 's/^model name[[:space:]]*: (.*)/\1/p' /proc/cpuinfo | head -n 1)
commit=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)
MPLBACKEND=Agg $python "$here/tables.py" "$data" "$out" \
  "benchmarks/landslide/run.sh${*:+ $*}" "$(date -u '+%Y-%m-%d %H:%M UTC')" \
  "$(nproc) cores, ${cpu:-unknown CPU}; load average at the end $(cut -d' ' -f1-3 /proc/loadavg)" \
  "$hostBefore" "$hostAfter" "$commit" "$bin" "$((finished - started))" "$sweepEndTime"
[[ "$out" == "$work" ]] || cp "$data" "$out/results.tsv"
# README.md's Results section (full runs only): results.md between the two markers.
readme="$here/README.md"
if [[ "$quick" == no && -f "$readme" ]] && grep -q '<!-- results:begin -->' "$readme" &&
  grep -q '<!-- results:end -->' "$readme"; then
  awk -v results="$out/results.md" '
    /<!-- results:begin -->/ {
      print
      while ((getline line < results) > 0) if (line !~ /^# /) print (line ~ /^## / ? "#" line : line)
      print ""
      skip = 1
      next
    }
    /<!-- results:end -->/ { skip = 0 }
    !skip' "$readme" >"$readme.tmp-$$"
  mv -f "$readme.tmp-$$" "$readme"
fi
echo
cat "$out/results.md"
if ((${#failures[@]})); then
  echo
  printf 'FAILED: %s\n' "${failures[@]}"
  exit 1
fi
