#!/usr/bin/env bash
# One malformed-input case: runs recur on it (bounded time) and checks the exit code and the
# first line of stderr, which must be a located "file:line:col: error: ..." message.
# usage: check-case.sh RECUR CASES_TSV NAME
set -u
recur=$1 table=$2 name=$3
dir=$(dirname "$table")/cases
line=$(awk -F'\t' -v n="$name" '$1 == n' "$table")
[ -n "$line" ] || { echo "no case $name in $table"; exit 1; }
want_rc=$(printf '%s' "$line" | cut -f2)
run=$(printf '%s' "$line" | cut -f3)
want=$(printf '%s' "$line" | cut -f4)
cd "$dir" || exit 1
cmd="${run//%s/$name}"
err=$(eval "timeout 20 \"$recur\" $cmd" 2>&1 >/dev/null)
rc=$?
first=$(printf '%s\n' "$err" | head -1)
fail=0
if [ "$rc" -ne "$want_rc" ]; then echo "exit code $rc, expected $want_rc"; fail=1; fi
if ! [[ "$first" =~ ^[^:\ ]+:[0-9]+:[0-9]+:\ error:\  ]]; then echo "not a located error: $first"; fail=1; fi
if [ "${first#"$want"}" = "$first" ]; then echo "first line of stderr: $first"; echo "expected to start:  $want"; fail=1; fi
if [ $fail -ne 0 ]; then echo "--- command: recur $cmd"; printf '%s\n' "$err" | head -20; fi
exit $fail
