#!/usr/bin/env python3
"""Real units (issue 15 item 2) end to end: scenarios with travel time on doors, a rate-0
corridor, rates and batteries per hour, a use window across midnight and a weekday
timetable, synthesised by the exact, large-scale and grid methods; every schedule is
re-verified by `recur verify`, and a per-hour file must plan exactly like the integer file
it scales to.

usage: real_units.py RECUR"""
import csv
import json
import os
import subprocess
import sys
import tempfile

from clitest import check, finish

recur = sys.argv[1]


def run(*args):
    return subprocess.run([recur, *args], capture_output=True, text=True)


def synth(path, method, out):
    p = run("synth", path, "--method", method, "--out", out, "--json", "--timeout", "120")
    try:
        doc = json.loads(p.stdout)
    except json.JSONDecodeError:
        doc = None
    check(p.returncode == 0 and doc is not None and doc["verdict"] == "recurrent",
          f"{os.path.basename(path)} --method {method}: exit {p.returncode}, {p.stderr[-300:]}")
    v = run("verify", path, "--schedule", os.path.join(out, "schedule.csv"))
    check(v.returncode == 0 and "verdict: recurrent" in v.stdout,
          f"{os.path.basename(path)} --method {method}: recur verify exit {v.returncode}")
    return doc


def places(out, robot):
    with open(os.path.join(out, "schedule.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["robot"] == robot]
    return [r["place"] for r in sorted(rows, key=lambda r: int(r["step"]))]


def write(tmp, name, text):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(text)
    return path


with tempfile.TemporaryDirectory() as tmp:
    # Doors of 2 steps (given, and 50 m at 0.01 m/s in 1 h steps) behind a corridor of rate 0.
    travel = write(tmp, "travel.yaml", """format: 1
name: travel
time: {step: 1h, period: 12, speed: 0.01}
building:
  chargers: [C1]
  rooms:
    Hall: {rate: 0, threshold: 1}
    R1: {rate: 1, threshold: 13}
    R2: {rate: 1, threshold: 13}
  doors:
    - [C1, Hall]
    - [Hall, R1, 2]
    - [Hall, R2, {length: 50}]
robots:
  B1: {start: C1, capacity: 12, charge: 3}
""")
    explain = run("synth", travel, "--explain").stdout
    check("door Hall-R1 = 2 steps (through Hall~R1.1)" in explain, "explain shows the door's steps")
    check("50 m at 0.01 m/s (time.speed) in steps of 60 min" in explain,
          "explain shows where a length door's steps came from")
    for method in ("exact", "large-scale", "grid"):
        out = os.path.join(tmp, "travel-" + method)
        synth(travel, method, out)
        seq = places(out, "B1")
        # Every arrival in R1 comes through its transit place, never straight from Hall.
        for a, b in zip(seq, seq[1:]):
            check(not ({a, b} == {"Hall", "R1"} or {a, b} == {"Hall", "R2"}),
                  f"travel {method}: a move {a}->{b} skips the door's transit place")
        check("R1" in seq and "R2" in seq, f"travel {method}: both rooms are visited")
        if method == "exact":
            with open(os.path.join(out, "schedule-clock.csv")) as f:
                acts = {r["place"]: r["activity"] for r in csv.DictReader(f)}
            check(acts.get("Hall~R1.1") == "move", "the clock CSV shows transit as a move")
            with open(os.path.join(out, "schedule.ics")) as f:
                check("Hall~R1" not in f.read(), "the calendar has no event for a transit place")

    # Rates and batteries per hour in 30 min steps, a window across midnight: the same
    # schedules as the integer file it scales to (rooms by 4 and 2, batteries by 4).
    per_hour = write(tmp, "perhour.yaml", """format: 1
name: per-hour
time: {step: 30m, period: 16, start: "22:00"}
building:
  chargers: [C1]
  rooms:
    Hall: {rate: 0, threshold: 1}
    R1: {rate: 0.5/h, threshold: 3}
    R2: {rate: 1/h, threshold: 4.5}
  doors: [[C1, Hall], [Hall, R1], [Hall, R2]]
robots:
  B1: {start: C1, capacity: 6, charge: 3/h, discharge: 1.5/h}
timetable:
  R1: ["23:00-01:00"]
""")
    integer = write(tmp, "integer.yaml", """format: 1
name: integer
time: {step: 30m, period: 16, start: "22:00"}
building:
  chargers: [C1]
  rooms:
    Hall: {rate: 0, threshold: 1}
    R1: {rate: 1, threshold: 12}
    R2: {rate: 1, threshold: 9}
  doors: [[C1, Hall], [Hall, R1], [Hall, R2]]
robots:
  B1: {start: C1, capacity: 24, charge: 6, discharge: 3}
timetable:
  R1: ["23:00-01:00"]
""")
    for method in ("exact", "large-scale", "grid"):
        a = synth(per_hour, method, os.path.join(tmp, "ph-" + method))
        b = synth(integer, method, os.path.join(tmp, "int-" + method))
        if a and b:
            check(a["energy"] == b["energy"],
                  f"per hour {method}: energy {a['energy']} equals the integer file's {b['energy']}")
            check(a.get("battery_unit") == 4 and abs(a["energy_file_units"] - a["energy"] / 4) < 1e-9,
                  f"per hour {method}: energy in the file's units")
            if method == "exact":
                check(places(os.path.join(tmp, "ph-exact"), "B1")[2:6].count("R1") == 0,
                      "no visit of R1 in its window 23:00-01:00 (steps 2..5)")

    # A week of 12 h steps from Monday 00:00: R1 in use on weekday mornings.
    week = write(tmp, "week.yaml", """format: 1
name: week
time: {step: 12h, period: 14, start_day: mon}
building:
  chargers: [C1]
  rooms:
    R1: {rate: 1, threshold: 4}
  doors: [[C1, R1]]
robots:
  B1: {start: C1, capacity: 4, charge: 2}
timetable:
  R1: {mon-fri: ["08:00-10:00"], sun: ["20:00-23:00"]}
""")
    explain = run("synth", week, "--explain").stdout
    check("-> in use at steps 0, 2, 4, 6, 8, 13" in explain, "weekday windows block their steps:\n" + explain)
    for method in ("exact", "large-scale"):
        out = os.path.join(tmp, "week-" + method)
        synth(week, method, out)
        seq = places(out, "B1")
        check(all(seq[t] != "R1" for t in (0, 2, 4, 6, 8, 13)), f"week {method}: R1 not visited in use")

    # A unit recur cannot read is a located error (exit 2).
    bad = write(tmp, "bad.yaml", open(per_hour).read().replace("0.5/h", "0.5/day"))
    p = run("synth", bad)
    check(p.returncode == 2 and "bad.yaml:8:" in p.stderr and "per hour, as 0.5/h" in p.stderr,
          f"a bad unit exits 2 with its line: {p.returncode} {p.stderr}")

finish("real_units")
