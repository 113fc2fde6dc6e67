#!/usr/bin/env bash
# Limits and interrupted runs (issue 5): every limit stops recur with exit 4 and a message
# naming the flag; a run killed with SIGKILL while writing its outputs leaves no partial file
# under a final name, and the next run gives the same files as an uninterrupted one.
# usage: limits_and_kill.sh RECUR SOURCE_DIR SHARED_DIR
set -u
recur=$1 src=$2 shared=$3
fail=0
expect_limit() {  # expect_limit FLAG-WORD command...
  local word=$1; shift
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  if [ $rc -ne 4 ] || ! grep -q -- "$word" <<<"$err"; then
    echo "FAIL: $* -> exit $rc, stderr: $(head -c 300 <<<"$err")"; fail=1
  else
    echo "ok: $word -> exit 4: $(head -1 <<<"$err")"
  fi
}
big="$shared/case-study/scaled_3r11.prism"
if [ -f "$big" ]; then
  expect_limit --max-states "$recur" check "$big" --max-states 20000
  expect_limit --memory-limit "$recur" check "$big" --memory-limit 150m
  expect_limit --timeout "$recur" check "$big" --timeout 1
else
  echo "skip: the limits on scaled_3r11.prism need ../shared/case-study (not in a clone): $big is absent"
fi
expect_limit --max-states "$recur" check "$src/tests/regression/die.pm" --max-states 3

# SIGKILL during output: kill recur model at several moments while it writes its files.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$recur" model "$src/examples/eleven-rooms.yaml" --out "$tmp/ref" >/dev/null 2>&1 || { echo "FAIL: reference run"; fail=1; }
for delay in 0.05 0.1 0.2 0.3 0.5; do
  out="$tmp/run"
  "$recur" model "$src/examples/eleven-rooms.yaml" --out "$out" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  for f in "$out"/*; do
    [ -e "$f" ] || continue
    if ! cmp -s "$f" "$tmp/ref/$(basename "$f")"; then echo "FAIL: partial file $(basename "$f") after kill at ${delay}s"; fail=1; fi
  done
done
"$recur" model "$src/examples/eleven-rooms.yaml" --out "$tmp/run" >/dev/null 2>&1 || { echo "FAIL: rerun"; fail=1; }
if ! diff -r "$tmp/ref" "$tmp/run" >/dev/null; then echo "FAIL: rerun after kills differs from an uninterrupted run"; diff -r "$tmp/ref" "$tmp/run" | head -5; fail=1; fi
stale=$(ls -A "$tmp/run" | grep -c 'recur-tmp' || true)
if [ "$stale" -ne 0 ]; then echo "FAIL: $stale stale temporary files after the rerun"; fail=1; fi
[ $fail -eq 0 ] && echo "limits and kill: all ok"
exit $fail
