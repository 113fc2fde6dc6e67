#!/usr/bin/env python3
"""Open-RMF in and out (issue 15 items 3 and 4): each demo map of open-rmf/rmf_demos
(tests/data/rmf: office, clinic, hotel, airport terminal) imports with `recur import rmf` and
synthesises to a verified recurrent schedule; the task requests that `recur synth --out`
writes (rmf-clean-tasks.json, rmf-patrol-tasks.json) have the shape of rmf_api_msgs'
robot_task_request / task_request with the fleet adapter's clean and patrol descriptions, and
say what schedule-clock.csv says. Bad maps give located errors (exit 2) or exit 3.

usage: rmf.py RECUR SOURCE_DIR [MAP...]   (MAP: office clinic hotel airport_terminal; default all)
"""
import csv
import datetime
import json
import os
import subprocess
import sys
import tempfile

recur, source = sys.argv[1], sys.argv[2]
maps = sys.argv[3:] or ["office", "clinic", "hotel", "airport_terminal"]
data = os.path.join(source, "tests", "data", "rmf")
# Import flags per map. The airport's ten spawned robots and rooms to visit twice a day get no
# schedule within the budget (the large-scale method's heuristics find none); a robot on each
# of its 16 chargers and rooms visited once a day do.
IMPORT_FLAGS = {"airport_terminal": ["--robots", "16", "--threshold", "96"]}
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
    return cond


def run(*args):
    return subprocess.run([recur] + list(args), capture_output=True, text=True)


# --- the schema shape, written down from rmf_api_msgs/schemas (robot_task_request.json,
# task_request.json) and rmf_fleet_adapter/schemas (task_description__clean.json ->
# event_description__clean.json, task_description__patrol.json, place.json). JSON Schema lets
# objects have other keys; these checks also refuse keys the schemas do not name, so that a
# misspelt key cannot pass.
ROBOT_TASK_REQUEST = {"type": str, "robot": str, "fleet": str, "request": dict}
TASK_REQUEST = {"unix_millis_earliest_start_time": int, "unix_millis_request_time": int,
                "priority": dict, "category": str, "description": object, "labels": list,
                "requester": str, "fleet_name": str}


def is_int(v):
    return isinstance(v, int) and not isinstance(v, bool)


def check_keys(obj, schema, required, where):
    if not check(isinstance(obj, dict), where + ": not an object"):
        return False
    for k in required:
        check(k in obj, where + ": required key %r missing" % k)
    for k, v in obj.items():
        if not check(k in schema, where + ": key %r is not in the schema" % k):
            continue
        t = schema[k]
        ok = is_int(v) if t is int else (t is object or isinstance(v, t))
        check(ok, where + ": %r must be %s" % (k, t.__name__))
    return True


def check_place(p, where):
    """place.json: a waypoint (string, or integer >= 0), or {waypoint, orientation?, hold_for?}."""
    def waypoint(w):
        return isinstance(w, str) or (is_int(w) and w >= 0)
    if isinstance(p, dict):
        check_keys(p, {"waypoint": object, "orientation": float, "hold_for": object},
                   ["waypoint"], where)
        check(waypoint(p.get("waypoint")), where + ": waypoint must be a string or index")
        if "hold_for" in p:
            check(isinstance(p["hold_for"], (int, float)) and not isinstance(p["hold_for"], bool),
                  where + ": hold_for must be a number")
    else:
        check(waypoint(p), where + ": a place must be a waypoint or an object")


def check_request(r, category, where):
    if not check_keys(r, ROBOT_TASK_REQUEST, ["type", "robot", "fleet", "request"], where):
        return
    check(r.get("type") == "robot_task_request", where + ": type must be robot_task_request")
    req = r.get("request", {})
    if not check_keys(req, TASK_REQUEST, ["category", "description"], where + ".request"):
        return
    check(req.get("category") == category, where + ": category %r" % req.get("category"))
    check(all(isinstance(x, str) for x in req.get("labels", [])), where + ": labels: strings")
    d = req.get("description")
    if category == "clean":
        check_keys(d, {"zone": str, "type": str}, ["zone"], where + ".description")
    else:
        if check_keys(d, {"places": list, "rounds": int}, ["places"], where + ".description"):
            check(d.get("rounds", 1) >= 1, where + ": rounds >= 1")
            for i, p in enumerate(d.get("places", [])):
                check_place(p, where + ".places[%d]" % i)


def millis(day, hhmm, day_number):
    h, m = map(int, hhmm.split(":"))
    t = datetime.datetime(day.year, day.month, day.day, tzinfo=datetime.timezone.utc)
    return int((t + datetime.timedelta(days=day_number - 1, hours=h, minutes=m)).timestamp() * 1000)


def check_tasks(out, scenario_rooms, name):
    day = datetime.date(2027, 3, 1)
    with open(os.path.join(out, "schedule-clock.csv")) as f:
        visits = [r for r in csv.DictReader(f) if r["activity"] == "visit"]
    with open(os.path.join(out, "rmf-clean-tasks.json")) as f:
        clean = json.load(f)
    with open(os.path.join(out, "rmf-patrol-tasks.json")) as f:
        patrol = json.load(f)
    check(isinstance(clean, list) and isinstance(patrol, list), name + ": arrays of requests")
    for i, r in enumerate(clean):
        check_request(r, "clean", "%s clean[%d]" % (name, i))
    for i, r in enumerate(patrol):
        check_request(r, "patrol", "%s patrol[%d]" % (name, i))
    # One clean task per visit of schedule-clock.csv, at its start, for its robot and room.
    got = [(r["robot"], r["request"]["description"]["zone"],
            r["request"]["unix_millis_earliest_start_time"]) for r in clean]
    want = [(v["robot"], v["place"], millis(day, v["start"], int(v["start_day"])))
            for v in visits]
    check(got == want, name + ": clean tasks differ from the visits of schedule-clock.csv")
    check(all(z in scenario_rooms for _, z, _ in got), name + ": a clean zone is not a room")
    # The patrols visit the same rooms in the same order, robot by robot.
    per_robot = {}
    for r in patrol:
        for p in r["request"]["description"]["places"]:
            per_robot.setdefault(r["robot"], []).append(p["waypoint"])
    visits_per_robot = {}
    for v in visits:
        visits_per_robot.setdefault(v["robot"], []).append(v["place"])
    check(per_robot == visits_per_robot, name + ": patrols differ from the visits")
    check(all(r["fleet"] == "demo-fleet" for r in clean + patrol), name + ": fleet")
    check(len(clean) > 0 and len(patrol) > 0, name + ": no task at all")


def rooms_of(scenario_text):
    """The room names of an imported scenario (the lines under `rooms:`)."""
    rooms, inside = set(), False
    for line in scenario_text.splitlines():
        if line.startswith("  rooms:"):
            inside = True
        elif inside and line.startswith("    ") and ":" in line:
            rooms.add(line.strip().split(":")[0].strip('"'))
        elif inside:
            inside = False
    return rooms


with tempfile.TemporaryDirectory() as tmp:
    for m in maps:
        path = os.path.join(data, m + ".building.yaml")
        scenario = os.path.join(tmp, m + ".yaml")
        flags = IMPORT_FLAGS.get(m, [])
        p = run("import", "rmf", path, "--out", scenario, *flags)
        if not check(p.returncode == 0, "%s: import exit %d: %s" % (m, p.returncode, p.stderr)):
            continue
        check("import: places: " in p.stderr and "import: doors: " in p.stderr and
              "import: robots: " in p.stderr, m + ": the report lacks places/doors/robots:\n" +
              p.stderr)
        # stdout and --out give the same text, and --out leaves no temporary file.
        q = run("import", "rmf", path, "--quiet", *flags)
        text = open(scenario).read()
        check(q.returncode == 0 and q.stdout == text and q.stderr == "",
              m + ": stdout differs from --out, or --quiet printed")
        check(sorted(os.listdir(tmp)) == sorted(n for n in os.listdir(tmp) if not n.startswith(".")),
              m + ": a temporary file was left")
        out = os.path.join(tmp, m + "-out")
        s = run("synth", scenario, "--out", out, "--json", "--quiet", "--timeout", "60",
                "--calendar-date", "2027-03-01", "--rmf-fleet", "demo-fleet")
        try:
            result = json.loads(s.stdout)
        except json.JSONDecodeError:
            check(False, "%s: synth exit %d, no JSON: %s" % (m, s.returncode, s.stderr))
            continue
        check(s.returncode == 0 and result.get("verdict") == "recurrent",
              "%s: synth exit %d, verdict %s" % (m, s.returncode, result.get("verdict")))
        check(result.get("method") in ("exact", "large-scale"), m + ": method " +
              str(result.get("method")))
        # The schedule is checked again from its CSV by recur verify.
        v = run("verify", scenario, "--schedule", os.path.join(out, "schedule.csv"), "--quiet")
        check(v.returncode == 0, "%s: verify of schedule.csv: exit %d" % (m, v.returncode))
        check_tasks(out, rooms_of(text), m)
        print("%s: %s, %s, energy %s" % (m, result.get("verdict"), result.get("method"),
                                        result.get("energy")))

    # Bad input: located errors (exit 2), unsupported coordinates (exit 3), bad options.
    bad = os.path.join(tmp, "bad.building.yaml")
    with open(bad, "w") as f:
        f.write("levels:\n  L1:\n    vertices:\n      - [0, 0, 0, a]\n    lanes:\n"
                "      - [0, 3, {}]\n")
    p = run("import", "rmf", bad)
    check(p.returncode == 2 and bad + ":6:13: error: a lane's second vertex 3" in p.stderr,
          "bad lane: exit %d: %s" % (p.returncode, p.stderr))
    check(p.stdout == "", "bad lane: something on stdout")
    geo = os.path.join(tmp, "geo.building.yaml")
    with open(geo, "w") as f:
        f.write("coordinate_system: web_mercator\nlevels:\n  L1: {}\n")
    p = run("import", "rmf", geo)
    check(p.returncode == 3 and p.stderr.startswith("unsupported: coordinate_system web_mercator"),
          "geographic: exit %d: %s" % (p.returncode, p.stderr))
    office = os.path.join(data, "office.building.yaml")
    for args, text in [(["--level", "L7"], "the map has no such level (it has L1)"),
                       (["--robots", "3"], "has 2 charger(s)"),
                       (["--step", "7m"], "does not divide a day"),
                       (["--speed", "fast"], "not a positive speed")]:
        p = run("import", "rmf", office, *args)
        check(p.returncode == 2 and text in p.stderr,
              "%s: exit %d: %s" % (" ".join(args), p.returncode, p.stderr))
    p = run("import", "osm", office)
    check(p.returncode == 2 and "unknown map format \"osm\"" in p.stderr, "import osm: " + p.stderr)
    kept = os.path.join(tmp, "kept.yaml")
    with open(kept, "w") as f:
        f.write("old\n")
    p = run("import", "rmf", bad, "--out", kept)
    check(open(kept).read() == "old\n", "a failed import overwrote --out")

for f in failures:
    print("FAIL:", f)
print("rmf: %d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
