#!/usr/bin/env bash
# Builds the libFuzzer targets with the asan-ubsan preset (clang++, ASan + UBSan, RECUR_FUZZ on) and runs each for a
# bounded time on a seed corpus: tests/fuzz/corpus/<target>/ plus the models and properties
# files of ../shared/prism-corpus, the bundled examples and the malformed-input corpus.
# Crashes are written to build/asan-ubsan/artifacts/. The mutation seed is fixed (RECUR_FUZZ_SEED,
# default 1) so that a CI run can be repeated; set it to 0 for a random seed in a long campaign.
# usage: tools/run-fuzzers.sh [SECONDS_PER_TARGET] [TARGET...]   (default 60 s; lang props scenario)
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift $(($# > 0 ? 1 : 0))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(lang props scenario)
shared=${RECUR_SHARED_DIR:-../shared}
lock=${RECUR_BUILD_LOCK:-/tmp/recur-build.lock}
flock "$lock" cmake --preset asan-ubsan >/dev/null
flock "$lock" cmake --build build/asan-ubsan --target lang_fuzzer props_fuzzer scenario_fuzzer -j2
work=build/asan-ubsan/fuzz-work
mkdir -p "$work/lang" "$work/props" "$work/scenario" build/asan-ubsan/artifacts
# Seeds: checked-in corpora, the PRISM corpus (models / properties), the bundled examples.
cp tests/fuzz/corpus/lang/* "$work/lang/" 2>/dev/null || true
cp tests/fuzz/corpus/props/* "$work/props/" 2>/dev/null || true
cp tests/fuzz/corpus/scenario/* examples/*.yaml "$work/scenario/" 2>/dev/null || true
if [ -d "$shared/prism-corpus" ]; then
  find "$shared/prism-corpus" -type f \( -name '*.prism' -o -name '*.nm' -o -name '*.pm' \) -size -64k \
    -exec cp -t "$work/lang/" {} + 2>/dev/null || true
  find "$shared/prism-corpus" -type f \( -name '*.props' -o -name '*.pctl' \) -size -16k \
    -exec cp -t "$work/props/" {} + 2>/dev/null || true
fi
cp tests/bad_input/cases/*.prism "$work/lang/" 2>/dev/null || true
cp tests/bad_input/cases/*.props "$work/props/" 2>/dev/null || true
cp tests/bad_input/cases/*.yaml "$work/scenario/" 2>/dev/null || true
# A scenario input may carry a schedule after a line "%%" (scenario_fuzzer.cpp): the bad
# schedules of the corpus go in behind the scenario they are checked against.
for c in tests/bad_input/cases/*.csv; do
  [ -e "$c" ] || continue
  { cat tests/bad_input/cases/base.yml; echo '%%'; cat "$c"; } >"$work/scenario/$(basename "$c").yaml"
done
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in "${targets[@]}"; do
  case $t in
    lang) extra=(-max_len=65536) ;;
    props) extra=(-max_len=65536) ;;
    scenario) extra=(-max_len=16384 -dict=tests/fuzz/scenario.dict) ;;
  esac
  echo "== ${t}_fuzzer: ${secs} s, seeds $(ls "$work/$t" | wc -l)"
  build/asan-ubsan/tests/fuzz/${t}_fuzzer "$work/$t" -max_total_time="$secs" -seed="${RECUR_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2048 \
    "${extra[@]}" -print_final_stats=1 -artifact_prefix=build/asan-ubsan/artifacts/${t}- \
    >"build/asan-ubsan/${t}_fuzzer.log" 2>&1 || status=1
  grep -E "^#[0-9]+.*(DONE|pulse|cov:)" "build/asan-ubsan/${t}_fuzzer.log" | tail -1 || true
  grep -E "stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)" \
    "build/asan-ubsan/${t}_fuzzer.log" || true
  grep -E "ERROR: |SUMMARY: " "build/asan-ubsan/${t}_fuzzer.log" | head -5 || true
done
exit $status
