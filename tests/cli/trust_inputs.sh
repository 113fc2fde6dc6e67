#!/usr/bin/env bash
# Issue 11 (part 2), "trust the inputs": each part runs recur on an input that crashed it, lost
# data, gave the wrong exit code or ran without limit, and checks what it does now.
# usage: trust_inputs.sh RECUR SOURCE_DIR PART      (exit 77: the part cannot run here)
set -u
recur=$1 src=$2 part=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
fail=0
bad() { echo "FAIL: $*"; fail=1; }
ok() { echo "ok: $*"; }
# Time and memory bounds hold for the release build; sanitizer builds (RECUR_SANITIZED=1, set
# by CMake for the asan-ubsan preset) run several times slower and larger, so there they are
# reported but not enforced.
within() {  # within VALUE LIMIT WHAT
  if [ "$1" -le "$2" ]; then ok "$3: $1 <= $2"
  elif [ "${RECUR_SANITIZED:-0}" = 1 ]; then ok "$3: $1 > $2 (not enforced under sanitizers)"
  else bad "$3: $1 > $2"; fi
}
# run NAME command...: stdout/stderr in NAME.out/NAME.err, exit code in $rc
run() {
  local name=$1; shift
  "$@" >"$name.out" 2>"$name.err"; rc=$?
}
expect_rc() {  # expect_rc WANT NAME WHAT
  if [ "$rc" -eq "$1" ]; then ok "$3 -> exit $rc"; else bad "$3 -> exit $rc, expected $1: $(head -c 400 "$2.err")"; fi
}
expect_err() {  # expect_err NAME TEXT
  if grep -qF -- "$2" "$1.err"; then ok "stderr says: $2"; else bad "stderr of $1 lacks \"$2\": $(head -c 400 "$1.err")"; fi
}

# A small scenario in the style of tests/bad_input/cases/base.yml; $1 replaces its rooms.
scenario() {
  cat <<EOF
format: 1
name: trust-inputs
time: {step: 1h, period: 6}
building:
  chargers: [C1, C2]
  rooms:
${1:-"    R1: {rate: 1, threshold: 12}
    R2: {rate: 1, threshold: 12, pr: 0.1}"}
  doors:
    - [C1, R1]
    - [R1, R2]
    - [R2, C2]
robots:
  B1: {start: C1, capacity: ${2:-8}, charge: 2}
timetable:
  R1: ["02:00-03:00"]
synthesis: {a_lot: 1e7, a_bit: 316, grid: 2}
EOF
}

case "$part" in
pr)
  # Room pr that add up to exactly 1 in decimal: M used to get the probability 1-(...) =
  # -1.1e-16 and fail in M.prism; now M builds.
  scenario "    R1: {rate: 1, threshold: 12, pr: 0.01}
    R2: {rate: 1, threshold: 12, pr: 0.2}
    R3: {rate: 1, threshold: 12, pr: 0.68}
    R4: {rate: 1, threshold: 12, pr: 0.11}" | sed 's/    - \[R2, C2\]/    - [R2, C2]\n    - [R2, R3]\n    - [R3, R4]/' >one.yaml
  run model "$recur" model one.yaml --out m
  expect_rc 0 model "model with pr 0.01+0.2+0.68+0.11"
  run build "$recur" check m/M.prism --prop 'filter(count, true)'
  expect_rc 0 build "M of pr adding up to exactly 1 builds"
  run grid "$recur" synth one.yaml --method grid --quiet
  [ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] && ok "grid method on it -> exit $rc" || bad "grid method -> exit $rc: $(head -c 400 grid.err)"
  # 4 x 0.25000000000001 is more than 1: refused at the flag, not as 'error' at every point.
  run sweep "$recur" sweep "$src/examples/reduced.yaml" --pr 0.25000000000001 --grid 1 --a-bit 316 --out sw
  expect_rc 2 sweep "sweep --pr 0.25000000000001 on 4 rooms"
  expect_err sweep "cumulative probability of 1.00000000000004"
  [ ! -e sw/results.jsonl ] || bad "the refused sweep wrote a journal"
  run sweep1 "$recur" sweep "$src/examples/reduced.yaml" --pr 0.25 --grid 1 --a-bit 316 --out sw1 --quiet
  expect_rc 0 sweep1 "sweep --pr 0.25 on 4 rooms (exactly 1)"
  grep -q '"class":"error"\|"class": "error"' sw1/results.jsonl && bad "a point of --pr 0.25 is an error: $(head -c 300 sw1/results.jsonl)"
  # The rooms' default pr (rate/threshold) add up to 2: only M needs a distribution.
  scenario "    R1: {rate: 6, threshold: 6}
    R2: {rate: 6, threshold: 6}" >over.yaml
  run exact "$recur" synth over.yaml --out ex --quiet
  if [ "$rc" -eq 0 ] || [ "$rc" -eq 1 ]; then ok "exact method with default pr adding up to 2 -> exit $rc"; else bad "exact method -> exit $rc: $(head -c 400 exact.err)"; fi
  [ ! -e ex/M.prism ] || bad "the exact method wrote an M whose pr are no distribution"
  printf 'step,robot,place\n' >stay.csv
  for t in 0 1 2 3 4 5 6; do echo "$t,B1,C1" >>stay.csv; done
  run verify "$recur" verify over.yaml --schedule stay.csv
  expect_rc 1 verify "verify with default pr adding up to 2 (the schedule fails CT)"
  run grid2 "$recur" synth over.yaml --method grid
  expect_rc 2 grid2 "grid method with default pr adding up to 2"
  expect_err grid2 "over.yaml:6:3: error: the rooms' pr add up to 2, more than 1 (a room without pr has rate/threshold); the grid method needs"
  run model2 "$recur" model over.yaml --out m2
  expect_rc 2 model2 "recur model with default pr adding up to 2"
  expect_err model2 "over.yaml:6:3: error:"
  ;;
report)
  # recur report --out into the synth folder overwrote its schedule.csv with plot data.
  scenario >s.yaml
  run synth "$recur" synth s.yaml --out o --quiet
  expect_rc 0 synth "synth"
  cp o/schedule.csv before.csv
  run report "$recur" report o --out o
  expect_rc 2 report "report o --out o"
  expect_err report "the folder being reported on"
  cmp -s before.csv o/schedule.csv && ok "schedule.csv untouched" || bad "schedule.csv changed"
  run report2 "$recur" report o --out o/.
  expect_rc 2 report2 "report o --out o/."
  mkdir -p other && cp o/scenario.yaml other/
  run report3 "$recur" report o --out other
  expect_rc 2 report3 "report o --out (another results folder)"
  run verify "$recur" verify o/scenario.yaml --schedule o/schedule.csv
  expect_rc 0 verify "verify the synth folder afterwards"
  ;;
merge)
  # sweep-merge replaced another sweep's journal and ignored its lock.
  grid=(--grid 1 --a-bit 316 --pr 0.1 --quiet)
  run a "$recur" sweep "$src/examples/reduced.yaml" "${grid[@]}" --out a
  expect_rc 0 a "sweep a"
  sed 's/^name: reduced/name: reduced-other/' "$src/examples/reduced.yaml" >other.yaml
  run b "$recur" sweep other.yaml "${grid[@]}" --out oth
  expect_rc 0 b "sweep of another scenario"
  cp oth/results.jsonl oth.before
  run merge "$recur" sweep-merge a --out oth
  expect_rc 2 merge "sweep-merge a --out (another sweep's folder)"
  expect_err merge "holds another sweep"
  cmp -s oth.before oth/results.jsonl && ok "the other sweep's journal is untouched" || bad "the other sweep's journal changed"
  # a folder whose journal a running sweep holds
  mkdir -p busy && cp a/sweep.json a/scenario.yaml busy/ && : >busy/results.jsonl
  # (a stand-in for the running sweep: holds the journal's lock for two seconds)
  python3 -c 'import fcntl, sys, time
f = open(sys.argv[1], "a"); fcntl.flock(f, fcntl.LOCK_EX); open(sys.argv[2], "w").close(); time.sleep(2)' \
    busy/results.jsonl locked &
  holder=$!
  for _ in $(seq 50); do [ -e locked ] && break; sleep 0.1; done
  run merge2 "$recur" sweep-merge a --out busy
  expect_rc 2 merge2 "sweep-merge into a folder a sweep is writing"
  expect_err merge2 "another recur sweep is writing to this folder"
  wait "$holder"
  # merging into the same sweep's folder keeps the records it holds
  run merge3 "$recur" sweep-merge a --out busy --quiet
  expect_rc 0 merge3 "sweep-merge a --out (a folder of the same sweep)"
  run merge4 "$recur" sweep-merge a --out fresh --quiet
  expect_rc 0 merge4 "sweep-merge a --out (a new folder)"
  ;;
sweep70)
  # A point stopped by an internal error: the sweep wrote it down and exited 0.
  run a "$recur" sweep "$src/examples/reduced.yaml" --grid 1 --a-bit 316 --pr 0.1 --out d --quiet
  expect_rc 0 a "sweep"
  python3 - d/results.jsonl <<'EOF'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
for d in lines:
    d["class"] = "error"
    d["message"] = "internal error: injected by trust_inputs.sh"
    d["schedule"] = []
    d["energy"] = None
open(sys.argv[1], "w").write("".join(json.dumps(d) + "\n" for d in lines))
EOF
  run b "$recur" sweep "$src/examples/reduced.yaml" --grid 1 --a-bit 316 --pr 0.1 --out d --quiet
  expect_rc 70 b "sweep whose point stopped on an internal error"
  expect_err b "internal error"
  [ -e d/summary.md ] && ok "summary.md written" || bad "summary.md missing"
  ;;
disk)
  # A full disk while the sweep writes its final files: exit 4, and summary.md still lands.
  if ! unshare -Urm true 2>/dev/null; then echo "skip: cannot make a private tmpfs (unshare)"; exit 77; fi
  run a "$recur" sweep "$src/examples/reduced.yaml" --grid 1 --a-bit 10,316 --pr 0.1 --out ref --quiet
  expect_rc 0 a "reference sweep"
  cat >inner.sh <<'EOF'
set -u
recur=$1 src=$2
mkdir -p mnt && mount -t tmpfs -o size=256k tmpfs mnt || exit 77
mkdir mnt/d && cp ref/results.jsonl ref/sweep.json ref/scenario.yaml mnt/d/
# fill the disk, then free two pages: room for the manifest's rewrite, summary.md and summary.json
dd if=/dev/zero of=mnt/fill bs=4096 2>/dev/null
truncate -s $(( $(stat -c %s mnt/fill) - 2 * 4096 )) mnt/fill
"$recur" sweep "$src/examples/reduced.yaml" --grid 1 --a-bit 10,316 --pr 0.1 --out mnt/d --quiet 2>err.txt
echo $? >rc.txt
ls mnt/d >files.txt
EOF
  unshare -Urm bash inner.sh "$recur" "$src"
  [ -e rc.txt ] || { echo "skip: the tmpfs could not be mounted"; exit 77; }
  rc=$(cat rc.txt)
  [ "$rc" -eq 4 ] && ok "full disk -> exit 4" || bad "full disk -> exit $rc, expected 4: $(cat err.txt)"
  grep -q "No space left on device" err.txt && ok "stderr: $(head -1 err.txt)" || bad "stderr: $(cat err.txt)"
  grep -qx summary.md files.txt && ok "summary.md written" || bad "summary.md missing: $(tr '\n' ' ' <files.txt)"
  grep -q recur-tmp files.txt && bad "temporary files left: $(tr '\n' ' ' <files.txt)"
  ;;
exact_range)
  # The exact method's range limits exited 2 without a location: unsupported (exit 3).
  scenario "" 300 >cap.yaml
  run cap "$recur" synth cap.yaml --method exact
  expect_rc 3 cap "exact method, capacity 300"
  expect_err cap "unsupported: the exact method handles a robot capacity (B1) up to 250, not 300"
  scenario | sed 's/period: 6/period: 100000/' >period.yaml
  run period "$recur" synth period.yaml --method exact
  expect_rc 3 period "exact method, period 100000"
  expect_err period "unsupported: the exact method handles a period (steps) up to 250, not 100000"
  ;;
flood)
  # 40,000 bad rows and 20,000 bad rooms: a screenful of errors, in linear time.
  scenario >s.yaml
  python3 -c '
print("step,robot,place")
for i in range(40000): print("%d,B1,NOPE%d" % (i % 7, i))' >rows.csv
  start=$(date +%s%N)
  run rows "$recur" verify s.yaml --schedule rows.csv
  took=$(( ($(date +%s%N) - start) / 1000000 ))
  expect_rc 2 rows "40,000 bad schedule rows"
  n=$(wc -l <rows.err)
  [ "$n" -le 61 ] && ok "$n lines of errors" || bad "$n lines of errors"
  expect_err rows "too many errors; only the first 20 are shown"
  within "$took" 5000 "ms"
  python3 -c '
for i in range(20000): print("    X%d: {rate: -1, threshold: 12}" % i)' >rooms.txt
  scenario "$(cat rooms.txt)" >rooms.yaml
  start=$(date +%s%N)
  run rooms "$recur" model rooms.yaml
  took=$(( ($(date +%s%N) - start) / 1000000 ))
  expect_rc 2 rooms "20,000 bad rooms"
  n=$(wc -l <rooms.err)
  [ "$n" -le 61 ] && ok "$n lines of errors" || bad "$n lines of errors"
  within "$took" 5000 "ms"
  ;;
formulas)
  # Formulas that double (2^24 nodes) and a chain of 5,000 formulas.
  { echo dtmc; for i in $(seq 0 22); do echo "formula f$i = f$((i + 1))+f$((i + 1));"; done
    echo "formula f23 = 1;"
    printf 'module M\n  x : [0..3] init 0;\n  [] x<f0 -> (x'"'"'=x+1);\n  [] x=3 -> true;\nendmodule\n'; } >double.prism
  start=$(date +%s%N)
  run double "$recur" check double.prism --prop 'P=? [ F x=3 ]' --memory-limit 500m
  took=$(( ($(date +%s%N) - start) / 1000000 ))
  expect_rc 2 double "doubling formulas"
  expect_err double "double.prism:2:1: error: formula 'f0' expands to more than 1048576 operations"
  within "$took" 5000 "ms"
  { echo dtmc; for i in $(seq 0 4998); do echo "formula f$i = f$((i + 1))+1;"; done
    echo "formula f4999 = 0;"
    printf 'module M\n  x : [0..3] init 0;\n  [] x<3 & f0>=0 -> (x'"'"'=x+1);\n  [] x=3 -> true;\nendmodule\n'; } >chain.prism
  start=$(date +%s%N)
  run chain "$recur" check chain.prism --prop 'P=? [ F x=3 ]'
  took=$(( ($(date +%s%N) - start) / 1000000 ))
  expect_rc 0 chain "a chain of 5,000 formulas"
  within "$took" 5000 "ms"
  ;;
model_limits)
  # recur model on 5,000 rooms wrote a 1.18 GB M.prism whatever the limits.
  python3 - <<'EOF' >big.yaml
n = 5000
print("format: 1\nname: big\ntime: {step: 1h, period: 6}\nbuilding:\n  chargers: [C1]\n  rooms:")
for i in range(n): print("    R%d: {rate: 1, threshold: 12, pr: 0.0001}" % i)
print("  doors:\n    - [C1, R0]")
for i in range(n - 1): print("    - [R%d, R%d]" % (i, i + 1))
print("robots:\n  B1: {start: C1, capacity: 8, charge: 2}")
EOF
  start=$(date +%s%N)
  run big "$recur" model big.yaml --out m --memory-limit 100m
  took=$(( ($(date +%s%N) - start) / 1000000 ))
  expect_rc 4 big "recur model on 5,000 rooms with --memory-limit 100m"
  expect_err big "limit reached: the PRISM model M of this scenario"
  [ ! -e m/M.prism ] && ok "no M.prism written" || bad "M.prism written"
  within "$took" 10000 "ms"
  ;;
grid_memory)
  # --memory-limit 200m at --gridresolution 20 peaked 24% above the limit.
  model="$src/../shared/case-study/reduced.prism"
  [ -f "$model" ] || { echo "skip: $model not found"; exit 77; }
  [ -x /usr/bin/time ] || { echo "skip: no /usr/bin/time"; exit 77; }
  /usr/bin/time -f "%M" -o peak.txt "$recur" check "$model" --props "$src/../shared/case-study/synth.props" \
    --gridresolution 20 --memory-limit 200m >/dev/null 2>grid.err
  rc=$?
  expect_rc 4 grid "grid resolution 20 under --memory-limit 200m"
  peak=$(tail -1 peak.txt)
  within "$peak" $((200 * 1024)) "peak KB"
  ;;
*) echo "unknown part $part"; exit 1 ;;
esac
[ $fail -eq 0 ] && echo "trust_inputs $part: all ok"
exit $fail
