#!/usr/bin/env python3
"""End-to-end tests of `recur synth` with the large-scale method and --method auto on
generated buildings (tools/generate-building.py): verified schedules with a lower bound and
a gap, the schedule re-verified by `recur verify`, an infeasible building explained in its
own words, and auto using the exact search on the paper's example."""
import json
import os
import subprocess
import sys
import tempfile

from clitest import check, finish, run_json

recur, root = sys.argv[1], sys.argv[2]


def generate(path, *args):
    text = subprocess.run([sys.executable, os.path.join(root, "tools", "generate-building.py"), *args],
                          check=True, capture_output=True, text=True).stdout
    with open(path, "w") as f:
        f.write(text)


def synth(*args):
    return run_json(recur, "synth", *args, "--json")


with tempfile.TemporaryDirectory() as tmp:
    # 24 offices, 3 robots, a day of 24 steps: large-scale finds and proves the optimum.
    b24 = os.path.join(tmp, "b24.yaml")
    generate(b24, "corridor", "--rooms", "24", "--robots", "3", "--period", "24", "--seed", "1")
    out = os.path.join(tmp, "out24")
    rc, doc, err = synth(b24, "--method", "large-scale", "--timeout", "60", "--out", out)
    check(rc == 0 and doc is not None, f"large-scale on 24 rooms exits 0 with JSON (rc {rc}, {err[-300:]})")
    if doc:
        check(doc["verdict"] == "recurrent", "the schedule is recurrent")
        check(doc["method"] == "large-scale", "method names the large-scale method")
        check(isinstance(doc["lower_bound"], int) and doc["lower_bound"] <= doc["energy"],
              "lower_bound is a number no greater than the energy")
        gap = (doc["energy"] - doc["lower_bound"]) / doc["energy"] if doc["energy"] else 0
        check(abs(doc["gap"] - gap) < 1e-9, "gap is (energy - lower_bound) / energy")
        check(doc["model_checked"], "M^sigma was model-checked")
        check(doc["exact"]["large_scale"]["rounds"] >= 1, "the large-scale block reports its rounds")
        v = subprocess.run([recur, "verify", b24, "--schedule", os.path.join(out, "schedule.csv")],
                           capture_output=True, text=True)
        check(v.returncode == 0, f"recur verify accepts the written schedule ({v.stdout[-200:]})")

    # auto on a big floor skips the exact search and still ends with a verified schedule
    # within its budget.
    b40 = os.path.join(tmp, "b40.yaml")
    generate(b40, "ward", "--rooms", "40", "--robots", "4", "--period", "48", "--seed", "2")
    rc, doc, err = synth(b40, "--timeout", "20")
    check(rc == 0 and doc is not None, f"auto on 40 rooms exits 0 within --timeout 20 (rc {rc}, {err[-300:]})")
    if doc:
        check(doc["method"] == "large-scale", "auto hands a 40-room floor to the large-scale method")
        check(doc["verdict"] == "recurrent", "and its schedule is recurrent")
        check(doc["lower_bound"] is not None and doc["gap"] is not None, "with a bound and a gap")

    # A room in use all day but its first step, and too dirty to wait: infeasible, and the
    # answer names the room.
    bad = os.path.join(tmp, "bad.yaml")
    with open(bad, "w") as f:
        f.write("""format: 1
name: blocked
time: {step: 1h, period: 6}
building:
  chargers: [C1]
  rooms:
    Near: {rate: 1, threshold: 4}
    Far: {rate: 1, threshold: 3}
  doors: [[C1, Near], [Near, Far]]
robots:
  B1: {start: C1, capacity: 6, charge: 2, discharge: 1}
timetable:
  Far: ["01:00-06:00"]
""")
    rc, doc, err = synth(bad, "--method", "large-scale")
    check(rc == 1 and doc is not None and doc["verdict"] == "infeasible",
          f"an impossible building is infeasible, exit 1 (rc {rc}, {err[-300:]})")
    if doc:
        check(any("Far" in b for b in doc["exact"].get("blocking", [])),
              "the answer names the room that blocks")
        check(doc["lower_bound"] is None and doc["gap"] is None, "no bound or gap without a schedule")

    # auto on the paper's school example is the exact search's optimum.
    rc, doc, err = synth(os.path.join(root, "examples", "school-one-robot.yaml"))
    check(rc == 0 and doc and doc["energy"] == 60 and doc["gap"] == 0 and
          doc["exact"]["status"] == "optimal",
          "auto on the school example: the optimum 60, gap 0")

finish("large_scale")
