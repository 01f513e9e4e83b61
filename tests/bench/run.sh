#!/usr/bin/env bash
# Runs one benchmark: tests/bench/run.sh NAME [--json] [more arguments for the benchmark].
# Builds what it needs (a Release build in build/) and prints a table, or JSON with --json.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
if [ $# -lt 1 ]; then
  echo "usage: tests/bench/run.sh NAME [--json]" >&2
  echo "benchmarks: $(cd "$root/tests/bench" && ls bench_*.cpp 2>/dev/null | sed 's/bench_//; s/\.cpp//' | tr '\n' ' ')" >&2
  exit 2
fi
name="$1"; shift
if [ ! -f "$root/tests/bench/bench_$name.cpp" ]; then
  echo "tests/bench/run.sh: no benchmark '$name'" >&2
  exit 2
fi
build="${ROADFUSE_BENCH_BUILD:-$root/build}"
ROADFUSE_TARGETS="bench_$name roadfuse" "$root/scripts/setup.sh" "$build" >/dev/null
exec "$build/bin/bench_$name" "$@"
