# Shared by run.sh and scatter.sh (sourced, not run): making a copy of tutorials/damBreak,
# editing its dictionaries, and reading the scores from its logs.

# Copies the inputs of tutorials/damBreak (no results) from the source tree REPO to DIR.
copyDamBreakCase() {
  local repo=$1 dir=$2
  mkdir -p "$dir"
  cp -r "$repo/tutorials/damBreak/system" "$repo/tutorials/damBreak/constant" \
    "$repo/tutorials/damBreak/martinMoyce1952_front.csv" "$dir/"
}

# Replaces the value of the first line `KEY value;` of FILE (the rest stays as it is).
setEntry() {
  local file=$1 key=$2 value=$3
  grep -Eq "^[[:space:]]*${key}[[:space:]]+[^;]*;" "$file" || {
    echo "${0##*/}: no '$key ...;' line in $file" >&2
    return 1
  }
  sed -E -i "0,/^([[:space:]]*)${key}[[:space:]]+[^;]*;/s//\1${key} ${value};/" "$file"
}

# The largest "volume drift ... max" over the materials in the solver's log, or nothing.
maxDrift() {
  sed -En 's/^ +volume drift +[^ ]+ +max +([0-9.eE+-]+) .*/\1/p' "$1" |
    awk 'NR == 1 || $1 > m { m = $1 } END { if (NR) printf "%.3e", m }'
}

# "RAW DELAY DELAYED" from compareFront's log ("front error (...): raw X%, after delay
# dT = D: Y%"), or nothing.
frontScores() {
  sed -En 's/^front error .*: raw ([0-9.]+|inf)%, after delay dT = ([0-9.]+): ([0-9.]+|inf)%.*/\1 \2 \3/p' "$1"
}
