#!/usr/bin/env bash
# The main job on bundled defaults: installs what is missing, builds, and checks a bundled
# G-code (an under-extruded 20 mm square) for gaps between adjacent roads with the embedded
# Onyx material. The sample is meant to show findings: the script succeeds when the check ran
# (roadfuse check itself exits 1 when it finds separated roads, for use as a print gate).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" "$root/build" >/dev/null
bin="$root/build/bin/roadfuse"
maps="$root/build/quickstart-maps"
sample="$root/gcode/square-underextruded.gcode"
echo "== roadfuse check $(basename "$sample") (material onyx, geometric fidelity)"
status=0
"$bin" check "$sample" --material onyx --svg "$maps" --no-cache || status=$?
echo
echo "SVG maps of every layer, roads coloured by predicted state: $maps"
echo "(roadfuse check exit status $status: 0 all roads join, 1 separated roads found)"
[ "$status" -le 1 ] || exit "$status"
