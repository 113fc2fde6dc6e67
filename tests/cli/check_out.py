#!/usr/bin/env python3
"""`recur check --out DIR` and `recur report DIR` on a check folder (issue 14): the folder holds
the --json document as results.json and each Pareto curve's vertices as pareto-K.csv, no
temporary file is left behind, the report draws the curve (SVG with both objectives as axis
labels) and lists every result, and neither command writes into another command's folder.
Exits 77 (skipped) when gnuplot is missing.

usage: check_out.py RECUR SOURCE_DIR WORK_DIR"""
import json
import os
import shutil
import subprocess
import sys

RECUR, SRC, WORK = sys.argv[1:4]
CASES = os.path.join(SRC, "tests", "cli", "cases")
MODEL, PROPS = os.path.join(CASES, "multi.prism"), os.path.join(CASES, "multi.props")


def run(args, want=0):
    p = subprocess.run([RECUR] + args, capture_output=True, text=True)
    if p.returncode != want:
        sys.exit(f"FAIL: recur {' '.join(args)} exited {p.returncode}, not {want}\n"
                 f"{p.stdout}\n{p.stderr}")
    return p


def without_times(doc):
    if isinstance(doc, dict):
        return {k: without_times(v) for k, v in doc.items() if not k.endswith("seconds")}
    if isinstance(doc, list):
        return [without_times(v) for v in doc]
    return doc


def expect(cond, what):
    if not cond:
        sys.exit("FAIL: " + what)


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
out = os.path.join(WORK, "multi")
p = run(["check", MODEL, "--props", PROPS, "--out", out])
expect("results written to " in p.stderr, "no note of the folder on stderr: " + p.stderr)
expect(sorted(os.listdir(out)) == ["pareto-4.csv", "results.json"],
       f"the folder holds {sorted(os.listdir(out))}")

# results.json is the --json document with the command and the input files.
doc = json.load(open(os.path.join(out, "results.json")))
printed = json.loads(run(["check", MODEL, "--props", PROPS, "--json"]).stdout)
expect(doc.pop("command") == "check", "no \"command\": \"check\"")
expect(doc.pop("model_file") == MODEL and doc.pop("props_file") == PROPS, "input files not named")
expect(without_times(doc) == without_times(printed), "results.json differs from --json")
pareto = doc["results"][3]
expect(pareto["pareto_objectives"] == ['Pmax=? [ F "A" ]', 'Pmax=? [ F "B" ]'],
       f"axes {pareto['pareto_objectives']}")

# The curve (hand-solved in multi.prism: from (0, 1) to (0.6, 0.4)), its columns the objectives.
csv = open(os.path.join(out, "pareto-4.csv")).read().splitlines()
expect(csv[1:] == ["0,1", "0.6,0.4"], f"pareto-4.csv points: {csv[1:]}")
expect(csv[0] == '"Pmax=? [ F ""A"" ]","Pmax=? [ F ""B"" ]"', f"pareto-4.csv header: {csv[0]}")

# A second run replaces the files (temporary file + rename), leaving nothing else behind: the
# curve is now result 1, and the earlier run's pareto-4.csv goes.
run(["check", MODEL, "--props", PROPS, "--property", "4", "--out", out, "--quiet"])
expect(sorted(os.listdir(out)) == ["pareto-1.csv", "results.json"],
       f"after a rerun the folder holds {sorted(os.listdir(out))}")
expect(len(json.load(open(os.path.join(out, "results.json")))["results"]) == 1, "not replaced")
run(["check", MODEL, "--props", PROPS, "--out", out, "--quiet"])
expect(sorted(os.listdir(out)) == ["pareto-4.csv", "results.json"],
       f"after a third run the folder holds {sorted(os.listdir(out))}")

if not shutil.which("gnuplot"):
    print("SKIP: the report needs gnuplot (apt-get install gnuplot-nox)")
    sys.exit(77)

# The report: the results table and the curve's picture.
run(["report", out, "--quiet"])
rep = os.path.join(out, "report")
for f in ["index.html", "pareto-curve-4.svg", "pareto-curve-4.png", "pareto-curve-4.csv",
          "pareto-curve-4.gp"]:
    expect(os.path.getsize(os.path.join(rep, f)) > 0, f"report/{f} missing or empty")
svg = open(os.path.join(rep, "pareto-curve-4.svg")).read()
for label in [">Pmax=? [ F \"A\" ]<", ">Pmax=? [ F \"B\" ]<", "Pareto front"]:
    expect(label in svg, f"the picture has no {label!r}")
html = open(os.path.join(rep, "index.html")).read()
for text in ["multi(P&gt;=0.3 [ F &quot;A&quot; ], P&gt;=0.7 [ F &quot;B&quot; ])", "<td>true</td>",
             "<td>false</td>", "0.5 (+/- 0)", "Pareto curve, 2 points", "Pareto curve of result 4",
             "data:image/svg+xml;base64,"]:
    expect(text in html, f"index.html has no {text!r}")
gp = open(os.path.join(rep, "pareto-curve-4.gp")).read()
expect("$FRONT << EOD\n0 1 " in gp and "\n0.6 0.4 " in gp, "the script's data is not the curve")

# Neither command writes into another's folder.
p = run(["report", out, "--out", out], want=2)
expect("the folder being reported on" in p.stderr, p.stderr)
other = os.path.join(WORK, "other")
run(["report", out, "--out", other, "--quiet"])
p = run(["check", MODEL, "--props", PROPS, "--out", other], want=2)
expect("index.html" in p.stderr, "check --out into a report folder: " + p.stderr)
p = run(["report", other], want=2)
expect("nor results.json (recur check --out writes it)" in p.stderr, p.stderr)

# A malformed results.json is bad input (exit 2), located by its path.
bad = os.path.join(WORK, "bad")
os.makedirs(bad)
open(os.path.join(bad, "results.json"), "w").write('{"command": "check", "results": [1]}')
p = run(["report", bad], want=2)
expect("results.json: error: malformed results of recur check" in p.stderr, p.stderr)
print("ok: check --out and report on a check folder")
