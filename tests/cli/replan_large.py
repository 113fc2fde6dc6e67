#!/usr/bin/env python3
"""End-to-end tests of `recur replan` on a generated 60-room building (tools/generate-building.py
corridor --rooms 60 --robots 6 --period 96 --seed 1), where --method auto replans with the
large-scale method: the schedule synth wrote, replanned from step 40, verified (simulator and
M^sigma) with a lower bound and its gap; a robot down in a room that then reaches its threshold
gives a proven cannot-keep naming the room; a robot down on its charger gives a verified
schedule with the next periods' cycle or, when the budget ends the next periods' synthesis
undecided, exit 4 and no claim."""
import csv
import json
import os
import subprocess
import sys
import tempfile

from clitest import check, finish, run_json

recur, root = sys.argv[1], sys.argv[2]


def run(*args):
    return run_json(recur, *args)


def verified(doc, what):
    check(doc["verdict"] == "replanned", f"{what}: verdict replanned")
    check(all(q["holds"] for q in doc["requirements"]), f"{what}: every requirement holds")
    ids = {q["id"] for q in doc["requirements"]}
    check({"MOVE", "BC", "CT", "UT", "FR", "omegaR", "omegaC"} <= ids,
          f"{what}: MOVE, BC, CT, UT and the rejoin condition are checked")
    check(doc["model_checked"], f"{what}: M^sigma was model-checked")
    check(isinstance(doc["lower_bound"], int) and doc["lower_bound"] <= doc["energy"],
          f"{what}: a lower bound no greater than the energy")
    gap = (doc["energy"] - doc["lower_bound"]) / doc["energy"] if doc["energy"] else 0
    check(abs(doc["gap"] - gap) < 1e-9, f"{what}: gap is (energy - lower_bound) / energy")
    check(doc["optimal"] == (doc["energy"] == doc["lower_bound"]),
          f"{what}: optimal exactly where the bound meets the energy")


with tempfile.TemporaryDirectory() as tmp:
    b60 = os.path.join(tmp, "b60.yaml")
    text = subprocess.run([sys.executable, os.path.join(root, "tools", "generate-building.py"),
                           "corridor", "--rooms", "60", "--robots", "6", "--period", "96",
                           "--seed", "1"], check=True, capture_output=True, text=True).stdout
    with open(b60, "w") as f:
        f.write(text)
    syn = os.path.join(tmp, "syn")
    p = subprocess.run([recur, "synth", b60, "--timeout", "20", "--out", syn, "--quiet"],
                       capture_output=True, text=True)
    check(p.returncode == 0, f"synth on 60 rooms exits 0 ({p.stderr[-300:]})")
    schedule = os.path.join(syn, "schedule.csv")
    place = {}
    with open(schedule) as f:
        for row in csv.DictReader(f):
            place[(int(row["step"]), row["robot"])] = row["place"].lstrip("'")

    # Nobody down: the plan in force from step 40 is the starting point; the replanned rest
    # is verified and rejoins the schedule's own cycle.
    out = os.path.join(tmp, "out40")
    rc, doc, err = run("replan", b60, "--schedule", schedule, "--at", "step:40", "--json",
                       "--out", out)
    check(rc == 0 and doc is not None, f"replan at step 40 exits 0 with JSON (rc {rc}, {err[-300:]})")
    if doc:
        verified(doc, "step 40")
        check(doc["method"] == "large-scale", "auto replans the 60-room building by the large-scale method")
        check({r["step"] for r in doc["schedule"]} == set(range(40, 97)), "rows are steps 40..96")
        with open(os.path.join(out, "schedule.csv")) as f:
            rows = list(csv.DictReader(f))
        check(len(rows) == 57 * 6, "schedule.csv holds steps 40..96 of the six robots")

    # B1 down in a room early in the day: nobody can clean it and it reaches its threshold
    # before the end of the period (proven without a next cycle).
    t_room = next(t for t in range(1, 50) if place[(t, "B1")].startswith("R"))
    rc, doc, err = run("replan", b60, "--schedule", schedule, "--at", f"step:{t_room}",
                       "--down", "B1", "--json")
    check(rc == 1 and doc is not None, f"B1 down in a room: exit 1 (rc {rc}, {err[-300:]})")
    if doc:
        check(doc["verdict"] == "cannot-keep", "B1 down in a room: cannot-keep")
        lost = [l for l in doc["lost_rooms"] if l["room"] == place[(t_room, "B1")]]
        check(len(lost) == 1 and lost[0]["alone"] and lost[0]["requirement"] == "CT",
              f"the room B1 stands in is lost, alone, by CT ({doc['lost_rooms'][:2]})")

    # B3 down on its charger: a verified schedule for the five others and their next cycle,
    # or exit 4 saying that the budget stopped the next periods' synthesis (never a claim).
    t_home = next(t for t in range(20, 90) if place[(t, "B3")] == "C3")
    rc, doc, err = run("replan", b60, "--schedule", schedule, "--at", f"step:{t_home}",
                       "--down", "B3", "--json")
    check(rc in (0, 4), f"B3 down on C3: exit 0 or 4 (rc {rc}, {err[-300:]})")
    if rc == 0 and doc:
        verified(doc, "B3 down")
        check(doc["next"]["verdict"] == "recurrent", "the next periods' cycle is recurrent")
    if rc == 4:
        check("next periods' schedule" in err and "cannot" not in err,
              f"exit 4 says what stopped and claims nothing ({err[-300:]})")

finish("replan_large")
