#!/usr/bin/env bash
# Golden test of the recur binary: CASE.t gives "# args: ...", "# exit: N", then the expected
# stdout after "--- stdout" and the expected stderr after "--- stderr". Timings are masked.
# usage: run-golden.sh RECUR CASE.t      (set RECUR_GOLDEN_UPDATE=1 to rewrite the case)
set -u
recur=$1 case=$2
cd "$(dirname "$case")" || exit 1
case=$(basename "$case")
args=$(sed -n 's/^# args: //p' "$case")
want_rc=$(sed -n 's/^# exit: //p' "$case")
mask() { sed -E 's#Usage: [^ ]*/recur#Usage: recur#; s/(Build time|Time): [0-9.e+-]+ s/\1: <t> s/; s/"(build_)?seconds": [0-9.e+-]+/"\1seconds": <t>/'; }
tmp=$(mktemp -d)
eval "timeout 60 \"$recur\" $args" >"$tmp/out" 2>"$tmp/err"
rc=$?
out=$(mask < "$tmp/out")
err=$(mask < "$tmp/err")
rm -rf "$tmp"
want_out=$(awk '/^--- stdout$/{f=1;next} /^--- stderr$/{f=0} f' "$case")
want_err=$(awk '/^--- stderr$/{f=1;next} f' "$case")
if [ "${RECUR_GOLDEN_UPDATE:-0}" = 1 ]; then
  { grep '^# ' "$case" | sed "s/^# exit: .*/# exit: $rc/"; echo '--- stdout'; printf '%s\n' "$out"; echo '--- stderr'; printf '%s\n' "$err"; } > "$case.new"
  mv "$case.new" "$case"
  exit 0
fi
fail=0
[ "$rc" = "$want_rc" ] || { echo "exit code $rc, expected $want_rc"; fail=1; }
[ "$out" = "$want_out" ] || { echo "stdout differs:"; diff <(printf '%s\n' "$want_out") <(printf '%s\n' "$out"); fail=1; }
[ "$err" = "$want_err" ] || { echo "stderr differs:"; diff <(printf '%s\n' "$want_err") <(printf '%s\n' "$err"); fail=1; }
exit $fail
