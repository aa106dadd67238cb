#!/usr/bin/env bash
# Layering test (ctest: script.layering): the library's areas include only from their own
# layer or below, as the data flows (README, "Source layout"):
#   core  <  io, geometry  <  mesh, materials, fem  <  solve  <  post
# and the library never includes from applications/, tests/ or benchmarks/.
set -euo pipefail

: "${PFEM_SOURCE_DIR:?set by ctest}"
cd "$PFEM_SOURCE_DIR/src"

declare -A layer=([core]=0 [io]=1 [geometry]=1 [mesh]=2 [materials]=2 [fem]=2 [solve]=3 [post]=4)
broken=()
for area in "${!layer[@]}"; do
  [[ -d $area ]] || continue
  while IFS=: read -r file included; do
    target=${included%%/*}
    if [[ -z "${layer[$target]+set}" ]]; then
      broken+=("$file includes $included (not a library area)")
    elif ((layer[$target] > layer[$area])); then
      broken+=("$file ($area) includes $included ($target is a higher layer)")
    fi
  done < <(grep -H -o '^#include "[^"]*"' "$area"/*.?pp | sed 's/#include "\(.*\)"/\1/')
done
if ((${#broken[@]})); then
  echo "layering: FAILED: ${#broken[@]} include(s) against the layers:" >&2
  printf '  %s\n' "${broken[@]}" >&2
  exit 1
fi
echo "layering: every include of src/ is from its own layer or below"
