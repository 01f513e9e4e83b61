#!/usr/bin/env bash
# The main job on bundled defaults: installs what is missing, builds, and checks a bundled
# G-code (an under-extruded 20 mm square) for gaps between adjacent roads with the embedded
# Onyx material. Exit status: that of `roadfuse check` (1 means it found separated roads).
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
echo "(exit status $status: 0 all roads join, 1 separated roads found)"
exit "$status"
