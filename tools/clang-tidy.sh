#!/usr/bin/env bash
# clang-tidy over recur's sources (src/, not the tests) with the checks of .clang-tidy, every
# warning an error. Uses the compile database of a configured build folder (default
# build/release, which the test command configures); clang reads gcc's flags except the
# gcc-only warning options, hence -Wno-unknown-warning-option.
# usage: tools/clang-tidy.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
[ -f "$build/compile_commands.json" ] || { echo "clang-tidy: no $build/compile_commands.json (configure first)"; exit 2; }
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! run-clang-tidy -p "$build" -j "$(nproc)" -quiet -extra-arg=-Wno-unknown-warning-option \
       "$PWD/src/" >"$log" 2>&1; then
  # Only the diagnostics: run-clang-tidy also echoes every command and warning count.
  grep -E 'error:|warning:' "$log" | grep -v 'warnings generated' | sort -u | head -50
  echo "clang-tidy: findings (above)"
  exit 1
fi
echo "clang-tidy: no findings in $(grep -c "\"file\": \"$PWD/src/" "$build/compile_commands.json") translation units (src/ only)"
