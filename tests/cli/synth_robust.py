#!/usr/bin/env python3
"""`recur synth --objective robust` on the school with two robots and a failing robot
(tests/cli/cases/robustness_school.yaml; docs/robustness.md): the margin-0 optimum is 36, a
25 % allowance gives the budget 36 + floor(36 * 25 / 100) = 45, margin 1 has no schedule
(batteries of 4), so the result is margin 0 and it is maximal. Checks that what the JSON
claims is what its own numbers show (the schedule is one of several optimal ones; which of
them is the search's tie-break, the same on every run, and no golden text pins it).

usage: synth_robust.py RECUR SOURCE_DIR"""
import json
import os
import subprocess
import sys

RECUR, SRC = sys.argv[1:3]
case = os.path.join(SRC, "tests", "cli", "cases", "robustness_school.yaml")
p = subprocess.run([RECUR, "synth", case, "--objective", "robust", "--max-extra-energy", "25%",
                    "--json"], capture_output=True, text=True, timeout=170)
if p.returncode != 0:
    sys.exit(f"FAIL: exit {p.returncode}\n{p.stderr}")
d = json.loads(p.stdout)
rob = d["robustness"]
r = rob["robust"]


def check(cond, what):
    if not cond:
        sys.exit(f"FAIL: {what}\n{json.dumps(r, indent=1)}")


check(d["verdict"] == "recurrent" and d["energy"] == 36, "the margin-0 optimum is 36")
check(r["base_energy"] == 36 and r["base_optimal"], "base: the proven margin-0 optimum")
check(r["budget"] == 36 + 36 * 25 // 100 == 45, "budget = E0 + floor(E0 * 25 / 100)")
tried = r["tried"]
check([t["margin"] for t in tried] == [0, 1], "margins 0 and 1 tried, in order")
check(tried[0]["status"] == "optimal" and tried[0]["energy"] == 36 and tried[0]["within_budget"],
      "margin 0 is within the budget")
check(tried[1]["status"] == "infeasible" and tried[1]["energy"] is None
      and not tried[1]["within_budget"], "margin 1 has no schedule")
check(r["margin"] == 0 and r["maximal"], "the result is margin 0, established as the largest")
# The chosen margin is the largest accepted one, and the schedule keeps it.
accepted = [t["margin"] for t in tried if t["within_budget"]]
check(r["margin"] == max(accepted), "the result is the largest accepted margin")
check(rob["margin"] == r["margin"] and min(rob["room_slack"], rob["battery_slack"]) >= r["margin"],
      "the schedule's least slack is at least its margin")
# Under the failing robot the schedule's violation probabilities are reported per margin. The
# margin-0 optimum is one of several schedules of energy 36 (the search's tie-break picks one),
# and some of them the failing robot cannot break: a probability, not its value.
for key in ("safety_violation_first_period", "violation_first_period"):
    e = tried[0][key]
    check(0 <= e["lower"] <= e["value"] <= e["upper"] <= 1, key + " is a probability with bounds")
check(tried[0]["method"] == "exact", "the school's chain fits: exact probabilities")
print("ok: margin", r["margin"], "maximal; budget", r["budget"], ";", r["stop"])
