#!/usr/bin/env python3
"""recur synth --out writes the schedule as a clock-time CSV, iCalendar files and waypoints
(issue 15 item 4). Each export is read back with an independent reader (Python's icalendar,
csv, json) and must give back schedule.csv step by step; the calendars must be valid RFC
5545 (CRLF, folded lines, the required properties) and repeat with the period.

usage: exports.py RECUR SOURCE_DIR       (exit 77 when python3-icalendar is missing)
"""
import csv
import datetime
import json
import os
import subprocess
import sys
import tempfile

try:
    import icalendar
except ImportError:
    # Debian's package is for Debian's interpreter; another python3 may come first on PATH.
    if os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") and \
            os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    print("skipped: python3-icalendar is not installed (tools/quickstart.sh installs it)")
    sys.exit(77)

recur, source = sys.argv[1], sys.argv[2]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def synth(scenario, out, *extra):
    p = subprocess.run([recur, "synth", scenario, "--quiet", "--out", out] + list(extra),
                       capture_output=True, text=True)
    check(p.returncode == 0, "%s: exit %d: %s" % (scenario, p.returncode, p.stderr))


def step_places(out):
    """{(robot, step): place} from schedule.csv, steps 0..T-1."""
    with open(os.path.join(out, "schedule.csv")) as f:
        rows = list(csv.DictReader(f))
    T = max(int(r["step"]) for r in rows)
    return {(r["robot"], int(r["step"])): r["place"] for r in rows if int(r["step"]) < T}, T


with tempfile.TemporaryDirectory() as tmp:
    # A 24 h day from 00:00 (two robots) and a 12-step period of 30 minutes from 22:00, which
    # crosses midnight.
    night = os.path.join(tmp, "night.yaml")
    with open(night, "w") as f:
        f.write("""format: 1
name: night shift
time: {step: 30m, period: 12, start: "22:00"}
building:
  chargers: [C1]
  rooms:
    Ward A: {threshold: 6}
    Ward B: {rate: 2, threshold: 9}
  doors: [[C1, Ward A], [Ward A, Ward B]]
robots:
  B1: {start: C1, capacity: 8, charge: 2}
""")
    cases = [(os.path.join(source, "examples", "school-two-robots.yaml"), 60, 0),
             (night, 30, 22 * 60)]
    for scenario, step_min, start_min in cases:
        out = os.path.join(tmp, os.path.basename(scenario) + ".out")
        synth(scenario, out, "--calendar-date", "2027-02-27")
        if failures:
            break
        want, T = step_places(out)
        first = datetime.datetime(2027, 2, 27) + datetime.timedelta(minutes=start_min)

        def step_of(dt):
            minutes = (dt - first).total_seconds() / 60
            check(minutes % step_min == 0, "%s: %s is not on a step" % (scenario, dt))
            return int(minutes // step_min)

        # iCalendar: the collective's calendar and one per robot.
        robots = sorted({r for r, _ in want})
        for name in ["schedule.ics"] + ["schedule-%s.ics" % r for r in robots]:
            raw = open(os.path.join(out, name), "rb").read()
            check(b"\r\n" in raw and b"\n" not in raw.replace(b"\r\n", b""),
                  "%s/%s: lines must end in CRLF" % (scenario, name))
            check(all(len(line) <= 75 for line in raw.split(b"\r\n")),
                  "%s/%s: a line longer than 75 octets" % (scenario, name))
            cal = icalendar.Calendar.from_ical(raw)
            check(str(cal.get("VERSION")) == "2.0" and cal.get("PRODID"),
                  "%s/%s: VERSION/PRODID" % (scenario, name))
            got = {}
            for ev in cal.walk("VEVENT"):
                for key in ("UID", "DTSTAMP", "DTSTART", "DTEND", "SUMMARY", "RRULE"):
                    check(ev.get(key) is not None, "%s/%s: event without %s" % (scenario, name, key))
                rule = ev.get("RRULE")
                period_min = T * step_min
                if period_min % 1440 == 0:
                    check(rule.get("FREQ") == ["DAILY"], "%s: RRULE %s" % (scenario, rule))
                else:
                    check(rule.get("FREQ") == ["HOURLY"] and rule.get("INTERVAL") == [period_min // 60],
                          "%s: RRULE %s" % (scenario, rule))
                robot = ev.get("SUMMARY").split(" ")[0]
                a, b = step_of(ev.get("DTSTART").dt), step_of(ev.get("DTEND").dt)
                for t in range(a, b):
                    check((robot, t) not in got, "%s/%s: two events at step %d" % (scenario, name, t))
                    got[(robot, t)] = str(ev.get("LOCATION"))
            expect = want if name == "schedule.ics" else {k: v for k, v in want.items()
                                                          if "schedule-%s.ics" % k[0] == name}
            check(got == expect, "%s/%s: the events do not give back schedule.csv" % (scenario, name))

        # The clock-time CSV.
        got = {}
        with open(os.path.join(out, "schedule-clock.csv")) as f:
            for r in csv.DictReader(f):
                start = (int(r["start_day"]) - 1) * 1440 + int(r["start"][:2]) * 60 + int(r["start"][3:])
                check(start - start_min == int(r["first_step"]) * step_min,
                      "%s: clock CSV start %s does not match step %s" % (scenario, r["start"], r["first_step"]))
                for t in range(int(r["first_step"]), int(r["last_step"]) + 1):
                    got[(r["robot"], t)] = r["place"]
        check(got == want, "%s: schedule-clock.csv does not give back schedule.csv" % scenario)

        # Waypoints: each robot's stays in order, dwell times adding up to the period.
        w = json.load(open(os.path.join(out, "waypoints.json")))
        for robot, points in w["robots"].items():
            check(sum(p["dwell_s"] for p in points) == T * step_min * 60,
                  "%s: %s's dwell times do not add up to the period" % (scenario, robot))
            for p in points:
                check(want[(robot, p["step"])] == p["place"], "%s: waypoint %s" % (scenario, p))

    # A second run with fewer robots removes the first run's per-robot calendars.
    out = os.path.join(tmp, "rerun")
    synth(os.path.join(source, "examples", "school-two-robots.yaml"), out)
    synth(os.path.join(source, "examples", "school-one-robot.yaml"), out)
    left = sorted(n for n in os.listdir(out) if n.startswith("schedule-") and n.endswith(".ics"))
    check(left == ["schedule-B1.ics"], "stale calendars left: %s" % left)

    # A bad date is a usage error.
    p = subprocess.run([recur, "synth", cases[0][0], "--calendar-date", "2027-02-30"],
                       capture_output=True, text=True)
    check(p.returncode == 2 and "2027-02-30" in p.stderr, "bad --calendar-date: exit %d %s" % (p.returncode, p.stderr))

for f in failures:
    print("FAIL:", f)
print("exports: %d failures" % len(failures))
sys.exit(1 if failures else 0)
