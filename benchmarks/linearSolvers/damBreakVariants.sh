#!/usr/bin/env bash
# Whole pfemFoamLikeSolver runs of tutorials/damBreak (a/16, to t = 0.2 s) with each
# linear solver / nonlinear iteration / refactorization variant of system/pfemSolution.
# Prints a markdown table; wall and user seconds are the smallest of $RUNS runs (the
# machine may be shared).
#   benchmarks/linearSolvers/damBreakVariants.sh <build folder> [runs]
set -euo pipefail
build=$(cd "${1:?usage: $0 <build folder> [runs]}" && pwd)
runs=${2:-3}
source=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/damBreakVariants.XXXXXX)
trap 'rm -rf "$work"' EXIT
# copyDamBreakCase (the tutorial's inputs, no results) and setEntry, shared with
# benchmarks/damBreak/run.sh and scatter.sh.
. "$source/benchmarks/damBreak/damBreakCase.sh"
copyDamBreakCase "$source" "$work/case"
cd "$work/case"
setEntry system/controlDict startFrom startTime  # rerun from 0
"$build/bin/blockPfemMesh" > log.blockPfemMesh
cp system/pfemSolution pfemSolution.base

echo "| linear | nonlinear | refactorize | steps (retries) | iterations/step | linear solve s | assembly s | meshing s | wall s | user s |"
echo "|---|---|---|---|---:|---:|---:|---:|---:|---:|"
for variant in "ldlt anderson whenSlow" "klu anderson whenSlow" \
               "umfpack anderson whenSlow" "sparseLU anderson whenSlow" \
               "ldlt fixedPoint whenSlow" "ldlt anderson everyStep" \
               "ldlt anderson everyIteration" "klu anderson everyIteration"; do
  set -- $variant
  cp pfemSolution.base system/pfemSolution
  printf 'linear { solver %s; }\nnonlinear { solver %s; refactorize %s; }\n' "$1" "$2" "$3" \
    >> system/pfemSolution
  bestWall=1e9; bestUser=1e9
  for ((r = 0; r < runs; ++r)); do
    /usr/bin/time -f "%e %U" -o time.txt "$build/bin/pfemFoamLikeSolver" -overwrite > log.solver
    read -r wall user < time.txt
    bestWall=$(awk -v a="$bestWall" -v b="$wall" 'BEGIN { print (b < a ? b : a) }')
    bestUser=$(awk -v a="$bestUser" -v b="$user" 'BEGIN { print (b < a ? b : a) }')
  done
  steps=$(grep -oE 'after [0-9]+ steps \([0-9]+ step retries\)' log.solver |
          sed -E 's/after ([0-9]+) steps \(([0-9]+) step retries\)/\1 (\2)/')
  perStep=$(grep -oE '\([0-9.]+ per step\)' log.solver | tr -d '()' | cut -d' ' -f1)
  split=$(grep 'wall time' log.solver)
  field() { echo "$split" | sed -E "s/.*$1 ([0-9.]+).*/\1/"; }
  echo "| $1 | $2 | $3 | $steps | $perStep | $(field 'linear solve') | $(field assembly) | $(field meshing) | $bestWall | $bestUser |"
done
