#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with ctest.
# Usage: tests/run.sh [BUILD_DIR] [extra cmake arguments...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-$root/build}"
shift || true
"$root/scripts/setup.sh" "$build_dir" "$@"
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)" ${ROADFUSE_CTEST_ARGS:-}
