#!/usr/bin/env python3
"""End-to-end tests of `recur synth` on small awkward buildings (docs/large-scale-method.md,
"Small awkward buildings"): the clinic of examples/clinic.yaml has no recurrent schedule, and
--method auto proves it with the time-expanded MILP without batteries before anything else and
says why in the building's words (the batteries' budget of steps away); with a third robot on a
third charger it gets a verified schedule whose energy `recur verify` confirms and whose bound
is no greater."""
import json
import os
import subprocess
import sys
import tempfile

from clitest import check, finish, run_json

recur, root = sys.argv[1], sys.argv[2]


def synth(*args):
    return run_json(recur, "synth", *args, "--json")


clinic = os.path.join(root, "examples", "clinic.yaml")
rc, doc, err = synth(clinic)
check(rc == 1 and doc is not None, f"the clinic exits 1 with JSON (rc {rc}, {err[-300:]})")
if doc:
    check(doc["verdict"] == "infeasible", f"the clinic is infeasible ({doc['verdict']})")
    check(doc["energy"] is None, "no energy without a schedule")
    x = doc["exact"]
    check(x["method"] == "milp", f"the time-expanded MILP decided it ({x['method']})")
    check(x["states_expanded"] == 0 and "without batteries" in x["reason"],
          f"the MILP without batteries decided it before the exact search ran ({x['reason']}, "
          f"{x['states_expanded']} states expanded)")
    blocking = " ".join(x.get("blocking", []))
    check("needs at least 33 robot-steps off the chargers" in blocking and "at most 32" in blocking,
          f"the reason is the batteries' budget: 33 steps away needed, 32 possible ({blocking})")

# The answer is labelled with the method that gave it: --method large-scale alone finds
# nothing here within a short budget, and says so as the large-scale method.
p = subprocess.run([recur, "synth", clinic, "--method", "large-scale", "--timeout", "6"],
                   capture_output=True, text=True)
check(p.returncode == 4, f"large-scale alone on the clinic: exit 4 ({p.returncode})")
check("large-scale method: unknown" in p.stdout and "exact method" not in p.stdout,
      f"the unknown answer is the large-scale method's ({p.stdout[-300:]})")

with tempfile.TemporaryDirectory() as tmp:
    with open(clinic) as f:
        text = f.read()
    text = text.replace("chargers: [C1, C2]", "chargers: [C1, C2, C3]")
    text = text.replace("    - [C2, Corridor]\n", "    - [C2, Corridor]\n    - [C3, Corridor]\n")
    text = text.replace("  B2: {start: C2, capacity: 12, charge: 2, discharge: 1}\n",
                        "  B2: {start: C2, capacity: 12, charge: 2, discharge: 1}\n"
                        "  B3: {start: C3, capacity: 12, charge: 2, discharge: 1}\n")
    three = os.path.join(tmp, "clinic-three.yaml")
    with open(three, "w") as f:
        f.write(text)
    out = os.path.join(tmp, "out")
    rc, doc, err = synth(three, "--timeout", "120", "--out", out)
    check(rc == 0 and doc is not None, f"three robots: exit 0 with JSON (rc {rc}, {err[-300:]})")
    if doc:
        check(doc["verdict"] == "recurrent", f"three robots: recurrent ({doc['verdict']})")
        check(isinstance(doc["energy"], int) and isinstance(doc["lower_bound"], int)
              and 0 <= doc["lower_bound"] <= doc["energy"],
              f"three robots: a bound no greater than the energy ({doc['lower_bound']}, {doc['energy']})")
        v = subprocess.run([recur, "verify", three, "--schedule", os.path.join(out, "schedule.csv"),
                            "--json"], capture_output=True, text=True)
        check(v.returncode == 0, f"recur verify accepts the schedule ({v.stdout[-200:]})")
        try:
            vdoc = json.loads(v.stdout)
            check(vdoc["energy"] == doc["energy"],
                  f"recur verify gives the same energy ({vdoc['energy']} vs {doc['energy']})")
        except (json.JSONDecodeError, KeyError) as e:
            check(False, f"recur verify --json: {e}")

finish("clinic")
