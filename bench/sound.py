#!/usr/bin/env python3
"""Cost of the sound default against PRISM's plain value iteration (issue 11): checks every
DTMC/MDP case of the corpus manifest whose property is an unbounded P, R or S query on the
largest models (by state count), and the examples named below, with `recur check --json`
and with `--plain-vi`, and prints model, states, property, sound value and bound, sound
seconds, plain-VI value and seconds (the "seconds" of the property: model construction is
excluded). One process per run.

The fixed rows: the largest corpus MDPs (consensus_multi3..5, whose manifest properties are
multi-objective), the repository's regression models (consensus N=2 K=16, oscillators 6-6),
and any --extra MODEL PROPERTY CONSTS (e.g. coin4.nm and oscillators 6-8, which are not in
the repository).

usage: bench/sound.py [--tool build/release/src/cli/recur] [--shared ../shared] [--top 8]
                      [--extra MODEL PROPERTY CONSTS]...
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--tool", default=os.path.join(here, "..", "build", "release", "src", "cli", "recur"))
ap.add_argument("--shared", default=os.path.join(here, "..", "..", "shared"))
ap.add_argument("--top", type=int, default=8, help="how many of the largest corpus models")
ap.add_argument("--extra", nargs=3, action="append", default=[], metavar=("MODEL", "PROPERTY", "CONSTS"),
                help="also this property of MODEL (CONSTS: a=1,b=2 or '')")
ap.add_argument("--timeout", type=float, default=120)
args = ap.parse_args()
corpus = os.path.join(args.shared, "prism-corpus")

# Unbounded operators only: no step bounds (<=, <, >=, > inside the path), no C<=/I=.
UNBOUNDED = re.compile(r"^\s*(P|Pmin|Pmax|R|Rmin|Rmax|S)(\{[^}]*\})?(min|max)?=\?\s*\[")
BOUNDED = re.compile(r"[FGUW]\s*[<>]=?|C\s*<=|I\s*=|\bX\b")


def run(cmd):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    except subprocess.TimeoutExpired:
        return None
    if p.returncode != 0:
        return None
    try:
        return json.loads(p.stdout)
    except ValueError:
        return None


def check(model, props, prop_index, consts, extra=()):
    cmd = [args.tool, "check", model, "--json"]
    if props.startswith("prop:"):
        cmd += ["--prop", props[5:]]
    else:
        cmd += ["--props", props, "--property", str(prop_index)]
    if consts:
        cmd += ["--const", consts]
    return run(cmd + list(extra))


rows = []
with open(os.path.join(corpus, "MANIFEST.tsv")) as f:
    for r in csv.DictReader(f, delimiter="\t"):
        if r["type"] not in ("dtmc", "mdp") or "gridresolution" in r.get("args", ""):
            continue
        text = r["property_text"]
        if not UNBOUNDED.match(text) or BOUNDED.search(text):
            continue
        rows.append(r)

# States per (model, constants): one sound run per distinct pair.
sizes = {}
for r in rows:
    key = (r["model"], r["constants"])
    if key in sizes:
        continue
    d = check(os.path.join(corpus, r["model"]), os.path.join(corpus, r["props"]), r["property"], r["constants"])
    sizes[key] = d["model"]["states"] if d else -1
largest = sorted({k for k in sizes if sizes[k] > 0}, key=lambda k: -sizes[k])[: args.top]

cases = [(os.path.join(corpus, r["model"]), os.path.join(corpus, r["props"]), r["property"], r["constants"])
         for r in rows if (r["model"], r["constants"]) in largest]
multi = os.path.join(corpus, "functionality/verify/mdps/multi-general")
reg = os.path.join(here, "..", "tests", "regression")
fixed = [(os.path.join(multi, "consensus_multi%d.nm" % k), "prop:Pmax=? [ F s1=4 & s2=4 & s3=4 ]", "", "")
         for k in (3, 4, 5)]
fixed += [(os.path.join(multi, "consensus_multi5.nm"), "prop:Pmin=? [ F s1=4 & s2=4 & s3=4 ]", "", "")]
fixed += [(os.path.join(reg, "consensus2.nm"), 'prop:R{"steps"}max=? [ F "finished" ]', "", ""),
          (os.path.join(reg, "consensus2.nm"), 'prop:Pmin=? [ F "finished" & "all_coins_equal_0" ]', "", ""),
          (os.path.join(reg, "oscillators6.prism"), 'prop:R{"time_to_synch"}=? [ F order_parameter >= lambda ]', "", "")]
for model, prop, consts in args.extra:
    fixed.append((model, "prop:" + prop, "", consts))
cases += fixed


def num(v):
    return "%.16g" % v if isinstance(v, float) else str(v)


print("| model | states | property | sound value (+/- bound) | sound s | plain VI value | plain VI s | ratio |")
print("| --- | ---: | --- | --- | ---: | --- | ---: | ---: |")
total_sound = total_plain = 0.0
for model, props, prop, consts in cases:
    s = check(model, props, prop, consts)
    p = check(model, props, prop, consts, ["--plain-vi"])
    if not s or not p:
        print("| %s | | property %s | failed | | | | |" % (os.path.relpath(model, corpus) if model.startswith(corpus) else model, prop))
        continue
    name = os.path.relpath(model, corpus) if model.startswith(os.path.abspath(corpus)) or model.startswith(corpus) else os.path.basename(model)
    if consts:
        name += " [%s]" % consts
    for rs, rp in zip(s["results"], p["results"]):
        eb = rs.get("error_bound")
        bound = "no bound" if eb is None else "%.2g" % eb
        ss, ps = rs["seconds"], rp["seconds"]
        total_sound += ss
        total_plain += ps
        ratio = "%.1f" % (ss / ps) if ps > 0 else ""
        print("| %s | %d | `%s` | %s (%s) | %.4f | %s | %.4f | %s |" % (
            name, s["model"]["states"], rs["property"].replace("|", "\\|"), num(rs["value"]), bound, ss,
            num(rp["value"]), ps, ratio))
    sys.stdout.flush()
print("\ntotal: sound %.3f s, plain VI %.3f s" % (total_sound, total_plain))
