#!/usr/bin/env bash
# The main job on bundled defaults: installs what is missing, builds, and runs roadfuse.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" "$root/build" >/dev/null
bin="$root/build/bin/roadfuse"
echo "== Feed calibration of the paper's single roads (Eq. 20)"
"$bin" calibrate --csv "$root/calibration/paper-onyx-single-road.csv" \
  -o "$root/build/paper-onyx-single-road.toml"
echo
echo "== The embedded material"
"$bin" materials show onyx
