#!/usr/bin/env bash
# ParaView smoke test (ctest: script.paraviewSmoke). Meshes a copy of tutorials/damBreak
# with blockPfemMesh, then lets ParaView's own reader open the case's .pvd and render it
# headless (paraviewSmoke.py says what is checked). Needs the private pvpython that
# `etc/installDependencies -test` unpacks (./Allrun -test does that) and xvfb-run:
# Debian's ParaView renders through GLX only, so it needs an X server.
set -euo pipefail

: "${PFEM_SOURCE_DIR:?set by ctest}" "${PFEM_BIN_DIR:?set by ctest}" "${PFEM_BUILD_DIR:?set by ctest}"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

fail() {
  echo "paraviewSmoke: FAILED: $*" >&2
  exit 1
}

# The private pvpython lives under the top-level build/ even when ctest runs another build
# folder; it must be called by its real path (through a symlink it cannot find paraview).
pvpython=""
for candidate in "$PFEM_BUILD_DIR/paraview/usr/bin/pvpython" \
  "$PFEM_SOURCE_DIR/build/paraview/usr/bin/pvpython"; do
  if [[ -x "$candidate" ]]; then
    pvpython=$candidate
    break
  fi
done
[[ -n "$pvpython" ]] || fail "no private pvpython under $PFEM_BUILD_DIR/paraview or" \
  "$PFEM_SOURCE_DIR/build/paraview; run 'etc/installDependencies -test' (./Allrun -test does)"
command -v xvfb-run >/dev/null || fail "xvfb-run not found; run 'etc/installDependencies -test'"
mesher="$PFEM_BIN_DIR/blockPfemMesh"
[[ -x "$mesher" ]] || fail "$mesher not built"
tutorial="$PFEM_SOURCE_DIR/tutorials/damBreak"
[[ -d "$tutorial" ]] || fail "$tutorial does not exist"

work=$(mktemp -d "${TMPDIR:-/tmp}/paraviewSmoke.XXXXXX")
trap 'status=$?; if ((status == 0)); then rm -rf "$work"; else echo "paraviewSmoke: kept $work" >&2; fi' EXIT

caseDir="$work/damBreak"
cp -r "$tutorial" "$caseDir"
# Only the inputs: a tutorial that was run in place may hold results and logs.
rm -rf "$caseDir"/log.* "$caseDir"/*.pvd "$caseDir"/postProcessing "$caseDir"/*.png
for entry in "$caseDir"/*; do
  name=$(basename "$entry")
  if [[ -d "$entry" && "$name" =~ ^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$ ]]; then
    rm -rf "$entry"
  fi
done

"$mesher" -case "$caseDir" >"$work/log.blockPfemMesh" 2>&1 ||
  { cat "$work/log.blockPfemMesh" >&2; fail "blockPfemMesh failed"; }
[[ -f "$caseDir/damBreak.pvd" ]] || fail "blockPfemMesh wrote no damBreak.pvd"

png="$work/damBreak.png"
# -a takes the first free display from -n on; starting the search at a random number keeps
# clear of an X server of an earlier run that is still shutting down (its lock file gone,
# its socket not yet), which made the test fail once in a while when run back to back.
# It still failed about once in twenty full ctest runs, in under 3 s (before ParaView had
# read anything: "bad X server connection"), and twice in a row while two test suites ran
# side by side on the 2 cores, so a failed attempt is shown and tried again, up to three
# times, on another display after a pause; a real fault of the files fails every attempt.
render() {
  xvfb-run -a -n $((100 + RANDOM % 800)) -s "-screen 0 1280x1024x24" \
    "$pvpython" "$here/paraviewSmoke.py" "$caseDir" "$png" >"$work/log.paraview" 2>&1
}
for attempt in 1 2 3; do
  render && break
  echo "paraviewSmoke: attempt $attempt failed; its output:" >&2
  cat "$work/log.paraview" >&2
  ((attempt < 3)) || fail "ParaView could not read or render the case"
  echo "paraviewSmoke: trying again on another display" >&2
  sleep $((2 * attempt))
done
cat "$work/log.paraview"
