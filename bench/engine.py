#!/usr/bin/env python3
"""Engine benchmark: builds and checks the largest corpus models and the paper's case-study
models with `recur check --json`, one process per row (so peak memory is that row's), and
prints states, transitions, build time, check time, wall time and peak memory as a table.
PRISM's figures for the case-study rows are quoted from ../shared/case-study/README.md (PRISM
4.x explicit engine on the same kind of 2-core machine).

usage: bench/engine.py [--tool build/release/src/cli/recur] [--shared ../shared] [--quick]
"""
import argparse
import json
import os
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--tool", default=os.path.join(here, "..", "build", "release", "src", "cli", "recur"))
ap.add_argument("--shared", default=os.path.join(here, "..", "..", "shared"))
ap.add_argument("--quick", action="store_true", help="skip the rows that take more than a few seconds")
args = ap.parse_args()
corpus = os.path.join(args.shared, "prism-corpus")
case = os.path.join(args.shared, "case-study")
synth = os.path.join(case, "synth.props")
consensus = os.path.join(corpus, "functionality/verify/mdps/multi-general")

# (name, model, [flags], PRISM's figure or "")
rows = [
    ("consensus_multi3 Pmax F", os.path.join(consensus, "consensus_multi3.nm"), ["--prop", "Pmax=? [ F s1=4 & s2=4 & s3=4 ]"], ""),
    ("consensus_multi4 Pmax F", os.path.join(consensus, "consensus_multi4.nm"), ["--prop", "Pmax=? [ F s1=4 & s2=4 & s3=4 ]"], ""),
    ("consensus_multi5 Pmax F", os.path.join(consensus, "consensus_multi5.nm"), ["--prop", "Pmax=? [ F s1=4 & s2=4 & s3=4 ]"], ""),
    ("consensus_multi5 Rmax C", os.path.join(consensus, "consensus_multi5.nm"), ["--prop", "Rmax=? [ C ]"], ""),
    ("msigma_frtrans_g2_omega (all props)", os.path.join(case, "msigma_frtrans_g2_omega.prism"), ["--props", os.path.join(case, "msigma_frtrans_g2_omega.props")], ""),
]
for g, prism in [(1, "12.0 s, 1.3 GB"), (2, "27.2 s, 3.1 GB"), (3, "54.6 s, 5.3 GB"), (4, "192.4 s, 11.3 GB")]:
    rows.append(("reduced.prism g=%d" % g, os.path.join(case, "reduced.prism"), ["--props", synth, "--gridresolution", str(g)], prism))
for g, prism in [(1, "16.6 s, 1.4 GB"), (4, "214.9 s, 11.8 GB")]:
    rows.append(("reduced_frtrans.prism g=%d" % g, os.path.join(case, "reduced_frtrans.prism"), ["--props", synth, "--gridresolution", str(g)], prism))
rows.append(("two_robots.prism g=1", os.path.join(case, "two_robots.prism"), ["--props", synth, "--gridresolution", "1"], "~9 min, 6.1 GiB"))
if not args.quick:
    rows.append(("two_robots.prism g=2", os.path.join(case, "two_robots.prism"), ["--props", synth, "--gridresolution", "2"], "no answer in 20 min"))
    rows.append(("scaled_3r11.prism g=1 (limit 1M states)", os.path.join(case, "scaled_3r11.prism"), ["--props", synth, "--gridresolution", "1", "--max-states", "1000000"], "heap full after 20 min"))

def run(model, flags):
    """Runs one check in its own process; returns (exit code, stdout, stderr, wall s, peak KB)."""
    cmd = [args.tool, "check", model, "--json"] + flags
    t0 = time.time()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out, err = p.communicate()
    wall = time.time() - t0
    return p.returncode, out, err, wall


def run_measured(model, flags):
    # os.wait4 gives this child's own rusage (ru_maxrss: its peak resident set, in KB).
    cmd = [args.tool, "check", model, "--json"] + flags
    t0 = time.time()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out = p.stdout.read()
    err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, out, err, time.time() - t0, usage.ru_maxrss

print("| model | states | transitions | build s | check s | wall s | peak MB | result | PRISM |")
print("|---|---:|---:|---:|---:|---:|---:|---|---|")
for name, model, flags, prism in rows:
    if not os.path.exists(model):
        print("| %s | (missing) |" % name)
        continue
    code, out, err, wall, peak = run_measured(model, flags)
    peak_mb = "%.0f" % (peak / 1024.0)
    if code != 0:
        msg = (err.strip().splitlines() or ["?"])[0][:60]
        print("| %s | | | | | %.2f | %s | exit %d: %s | %s |" % (name, wall, peak_mb, code, msg, prism))
        continue
    d = json.loads(out)
    m = d["model"]
    check = sum(r.get("seconds", 0) for r in d["results"])
    vals = [r["value"] for r in d["results"]]
    res = json.dumps(vals[0]) if len(vals) == 1 else "%d results" % len(vals)
    print("| %s | %d | %d | %.3f | %.3f | %.2f | %s | %s | %s |" % (
        name, m["states"], m["transitions"], m["build_seconds"], check, wall, peak_mb, res[:60], prism))
    sys.stdout.flush()
