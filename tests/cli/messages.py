#!/usr/bin/env python3
"""Messages people read (issue 15 item 5), through the recur binary:
- synth --objective pareto --out writes one schedule per front point, named by the point,
  each of which `recur verify` accepts with the point's energy; every point and the run
  report the worst contamination also as a share of the room's threshold;
- --max-contamination (absolute, and as a share of each room's threshold) gives the least
  energy under the cap: the front point with the most contamination within it;
- a cap that no schedule meets is infeasible, and `recur report` draws that folder: what
  blocks, on the building, instead of refusing it;
- --progress writes plain progress lines when stderr is a file; --quiet silences them; with
  --json stdout holds the document alone.

usage: messages.py RECUR SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

recur, source = sys.argv[1], sys.argv[2]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def run(*args):
    return subprocess.run([recur] + list(args), capture_output=True, text=True, timeout=170)


with tempfile.TemporaryDirectory() as tmp:
    # The reduced building with thresholds 14: a front of two points (worst contamination 12
    # at energy 40, 11 at 53).
    scenario = os.path.join(tmp, "reduced-14.yaml")
    with open(os.path.join(source, "examples", "reduced.yaml")) as f:
        open(scenario, "w").write(f.read().replace("threshold: 12", "threshold: 14"))

    out = os.path.join(tmp, "front")
    p = run("synth", scenario, "--objective", "pareto", "--out", out, "--json")
    check(p.returncode == 0, "pareto synth: exit %d: %s" % (p.returncode, p.stderr))
    doc = json.loads(p.stdout)
    points = doc["exact"]["pareto"]["points"]
    check(len(points) >= 2, "the front has %d points, expected 2" % len(points))
    for pt in points:
        name = "pareto-worst-%d-energy-%d.csv" % (pt["worst_contamination"], pt["energy"])
        check(pt["schedule"] == name, "point %s names %s" % (pt, pt["schedule"]))
        path = os.path.join(out, name)
        check(os.path.exists(path), "no schedule file %s" % name)
        if not os.path.exists(path):
            continue
        v = run("verify", scenario, "--schedule", path, "--json")
        check(v.returncode == 0, "verify %s: exit %d" % (name, v.returncode))
        vd = json.loads(v.stdout)
        check(vd["energy"] == pt["energy"], "%s verifies with energy %s" % (name, vd["energy"]))
        # Every room has threshold 14: the share is the worst contamination over 14.
        check(abs(pt["worst_contamination_share"] - pt["worst_contamination"] / 14) < 1e-9,
              "point %s: share %s" % (name, pt["worst_contamination_share"]))
        check(pt["worst_contamination_room"] in ("R1", "R2", "R3", "R4"), "point %s: room" % name)
    check(abs(doc["exact"]["worst_contamination_share"] -
              doc["exact"]["worst_contamination"] / 14) < 1e-9, "the run's share")
    # A stale point of an earlier run is removed.
    open(os.path.join(out, "pareto-worst-99-energy-1.csv"), "w").write("stale")
    p = run("synth", scenario, "--objective", "pareto", "--out", out, "--quiet")
    check(not os.path.exists(os.path.join(out, "pareto-worst-99-energy-1.csv")),
          "a stale Pareto point file survives a rerun")
    text = run("synth", scenario, "--objective", "pareto").stdout
    check("share of threshold" in text and "85.7% (R" in text,
          "the text front lacks the shares:\n" + text)

    # The least energy under a cap: the front point with the most contamination within it.
    for cap, limit in (("11", 11), ("80%", 11), ("12", 12)):
        p = run("synth", scenario, "--max-contamination", cap, "--json")
        check(p.returncode == 0, "cap %s: exit %d: %s" % (cap, p.returncode, p.stderr))
        d = json.loads(p.stdout)
        want = min(pt["energy"] for pt in points if pt["worst_contamination"] <= limit)
        check(d["energy"] == want, "cap %s: energy %s, the front says %s" % (cap, d["energy"], want))
        check(d["exact"]["worst_contamination"] <= limit, "cap %s: worst %s" %
              (cap, d["exact"]["worst_contamination"]))
        check(d["exact"]["max_contamination"] == cap, "cap %s: not reported" % cap)

    # A cap no schedule meets, and the report of that folder.
    blocked = os.path.join(tmp, "blocked")
    p = run("synth", scenario, "--max-contamination", "50%", "--out", blocked, "--json")
    check(p.returncode == 1 and json.loads(p.stdout)["verdict"] == "infeasible",
          "cap 50%%: exit %d %s" % (p.returncode, p.stdout[:200]))
    r = run("report", blocked, "--json")
    check(r.returncode == 0, "report of an infeasible folder: exit %d: %s" %
          (r.returncode, r.stderr))
    if r.returncode == 0:
        folder = os.path.join(blocked, "report")
        html = open(os.path.join(folder, "index.html")).read()
        check("No schedule" in html and "What blocks every schedule" in html,
              "the page does not say what blocks")
        check('<figure id="building">' in html, "the page draws no building")
        verdicts = json.load(open(os.path.join(blocked, "verdicts.json")))
        for b in verdicts["exact"].get("blocking", []):
            check(b.replace("..", "..") in html, "the page lacks the blocking entry %s" % b)
        dot = open(os.path.join(folder, "building.dot")).read()
        named = {b.split(": ")[0] for b in verdicts["exact"].get("blocking", [])}
        check(named, "the large-scale method's blocking list is empty")
        for room in named:
            check('"%s" [shape=ellipse, fillcolor=' % room in dot and "#d62728" in dot,
                  "building.dot does not mark %s" % room)

    # Progress lines when stderr is a file.
    small = os.path.join(source, "examples", "reduced.yaml")
    p = run("synth", small, "--progress")
    lines = p.stderr.splitlines()
    check(p.returncode == 0 and lines and all(l.startswith("recur: ") for l in lines),
          "--progress: stderr %r" % p.stderr[:300])
    check("\r" not in p.stderr and "\033" not in p.stderr, "--progress writes terminal codes")
    check("recur: " not in p.stdout, "--progress lines on stdout")
    p = run("synth", small)
    check(p.stderr == "", "progress without --progress on a file: %r" % p.stderr[:200])
    p = run("synth", small, "--progress", "--quiet")
    check(p.stderr == "" and p.stdout == "", "--quiet does not silence --progress")
    p = run("synth", small, "--progress", "--json")
    check(p.stderr.startswith("recur: "), "--progress --json: no progress on stderr")
    try:
        json.loads(p.stdout)
    except ValueError:
        failures.append("--progress --json: stdout is not one JSON document")

for f in failures:
    print("FAIL:", f)
print("ok" if not failures else "%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
