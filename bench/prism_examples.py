#!/usr/bin/env python3
"""The engine at scale: the large models of PRISM's own benchmark suite, recur against PRISM in
the same run (issue 13).

Each row is one property on one model, checked in its own process, so that the wall time and
the peak memory (os.wait4's ru_maxrss of that child; the JVM included for PRISM) are that row's.
recur runs its sound default (docs/numerics.md); PRISM runs its default engine with
-javamaxmem 8g. With PRISM_DIR unset (or --no-prism) only recur's columns are printed.

The DTMC rows (crowds, nand, egl) are the interval models of PRISM's test suite
(prism-tests/functionality/verify/idtmcs/*_int.prism) with every interval
[x*(1-err), x*(1+err)] replaced by its midpoint x: the point models of PRISM's case studies.
They are written to a temporary folder at start.

usage: PRISM_DIR=/work/prism/prism flock /work/cpu.lock bench/prism_examples.py \
           [--tool build/release/src/cli/recur] [--examples /work/prism] [--timeout 600] \
           [--row-timeout rabin=150,...] [--rows crowds,consensus-min,...] [--prism-skip KEYS] [--no-prism]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--tool", default=os.path.join(here, "..", "build", "release", "src", "cli", "recur"))
ap.add_argument("--examples", default="/work/prism",
                help="PRISM's source tree (holding prism-examples and prism-tests)")
ap.add_argument("--timeout", type=float, default=600, help="seconds per run (per tool and row)")
ap.add_argument("--row-timeout", default="", help="per-row timeouts, e.g. rabin=150,consensus-rmax=150")
ap.add_argument("--prism-skip", default="consensus-rmax",
                help="comma-separated rows without a PRISM run (default: consensus-rmax, not measured by the issue)")
ap.add_argument("--rows", default="", help="comma-separated row keys (default: all)")
ap.add_argument("--no-prism", action="store_true", help="recur's columns only")
ap.add_argument("--recur-args", default="", help="extra arguments for recur check")
args = ap.parse_args()
prism_dir = "" if args.no_prism else os.environ.get("PRISM_DIR", "")

ex = os.path.join(args.examples, "prism-examples")
idtmcs = os.path.join(args.examples, "prism-tests", "functionality", "verify", "idtmcs")
tmp = tempfile.mkdtemp(prefix="recur-prism-examples-")

INTERVAL = re.compile(r"\[\s*([^\[\],]+?)\s*\*\s*\(\s*1\s*-\s*(\w+)\s*\)\s*,\s*([^\[\],]+?)\s*\*\s*\(\s*1\s*\+\s*\2\s*\)\s*\]")


def point_model(name):
    """The point DTMC of an interval model: [x*(1-e), x*(1+e)] becomes (x)."""
    src = os.path.join(idtmcs, name + "_int.prism")
    if not os.path.exists(src):
        return src
    text = open(src).read()

    def mid(m):
        if m.group(1).replace(" ", "") != m.group(3).replace(" ", ""):
            sys.exit("%s: interval %s is not of the form [x*(1-e),x*(1+e)]" % (src, m.group(0)))
        return "(" + m.group(1) + ")"

    text = INTERVAL.sub(mid, text)
    out = os.path.join(tmp, name + ".pm")
    open(out, "w").write(text)
    return out


consensus = os.path.join(ex, "mdps", "consensus", "coin6.nm")
rabin = os.path.join(ex, "mdps", "rabin", "rabin5.nm")
# (key, name, model, constants, property)
rows = [
    ("crowds", "crowds TotalRuns=6 CrowdSize=15", point_model("crowds"), "TotalRuns=6,CrowdSize=15,err=0",
     "P=? [ F observe0 > 1 ]"),
    ("consensus-c1", "consensus N=6 K=2", consensus, "K=2", 'P>=1 [ F "finished" ]'),
    ("consensus-min", "consensus N=6 K=2", consensus, "K=2", 'Pmin=? [ F "finished"&"all_coins_equal_1" ]'),
    ("consensus-max", "consensus N=6 K=2", consensus, "K=2", 'Pmax=? [ F "finished"&!"agree" ]'),
    ("consensus-rmax", "consensus N=6 K=2", consensus, "K=2", 'R{"steps"}max=? [ F "finished" ]'),
    ("rabin", "rabin N=5", rabin, "", 'Pmax=? [ F "one_critical" ]'),
    ("nand", "nand N=40 K=2", point_model("nand"), "N=40,K=2,err=0,err2=0", "P=? [ F s=4 & z/N<0.1 ]"),
    ("egl", "egl N=5 L=8", point_model("egl"), "N=5,L=8,err=0", 'R{"messages_A_needs"}=? [ F phase=4 ]'),
]
if args.rows:
    keep = set(args.rows.split(","))
    rows = [r for r in rows if r[0] in keep]


row_timeout = dict((k, float(v)) for k, v in (x.split("=") for x in args.row_timeout.split(",") if x))
prism_skip = set(x for x in args.prism_skip.split(",") if x)


def run_measured(cmd, timeout):
    """Runs cmd in its own process; returns (exit code or 'timeout', stdout, stderr, wall s, peak MB)."""
    t0 = time.time()
    with tempfile.TemporaryFile() as fo, tempfile.TemporaryFile() as fe:
        p = subprocess.Popen(cmd, stdout=fo, stderr=fe, start_new_session=True)
        timed_out = False
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            if time.time() - t0 > timeout:
                os.killpg(p.pid, 9)  # the whole group: PRISM's script runs a JVM below it
                timed_out = True
                _, status, usage = os.wait4(p.pid, 0)
                break
            time.sleep(0.02)
        wall = time.time() - t0
        fo.seek(0)
        fe.seek(0)
        out, err = fo.read().decode(errors="replace"), fe.read().decode(errors="replace")
    code = "timeout" if timed_out else os.waitstatus_to_exitcode(status)
    return code, out, err, wall, usage.ru_maxrss / 1024.0


def recur_row(model, consts, prop, timeout):
    cmd = [args.tool, "check", model, "--prop", prop, "--json"] + (["--const", consts] if consts else [])
    cmd += args.recur_args.split()
    code, out, err, wall, peak = run_measured(cmd, timeout)
    if code != 0:
        msg = (err.strip().splitlines() or ["?"])[-1][:60] if code != "timeout" else ""
        return {"wall": wall, "peak": peak, "result": "%s %s" % ("timeout" if code == "timeout" else "exit %s" % code, msg)}
    d = json.loads(out)
    m = d["model"]
    r = d["results"][0]
    value = r.get("value")
    bound = r.get("error_bound")
    if isinstance(value, bool):
        value = "true" if value else "false"  # PRISM's spelling, not Python's
    if bound is None:
        text = str(value)
    elif isinstance(bound, (int, float)):
        text = "%s (+/- %.2g)" % (value, bound)
    else:
        text = "%s (+/- %s)" % (value, bound)
    return {"wall": wall, "peak": peak, "states": m.get("states"), "transitions": m.get("transitions"),
            "build": m.get("build_seconds", m.get("seconds")), "check": r.get("seconds"), "result": text}


def prism_row(model, consts, prop, timeout):
    pf = os.path.join(tmp, "prop.props")
    open(pf, "w").write(prop + "\n")
    cmd = [os.path.join(prism_dir, "bin", "prism"), "-javamaxmem", "8g", model, pf]
    if consts:
        cmd += ["-const", consts]
    code, out, err, wall, peak = run_measured(cmd, timeout)
    m = re.search(r"^Result: (.*)$", out, re.M)
    if code != 0 or not m:
        lines = [l for l in (out + err).splitlines() if "rror" in l]
        return {"wall": wall, "peak": peak, "result": ("timeout" if code == "timeout" else "exit %s" % code) + " " + (lines[0][:60] if lines else "")}
    return {"wall": wall, "peak": peak, "result": m.group(1).split(" (")[0]}


head = "| model | states | transitions | property | recur build s | recur check s | recur wall s | recur peak MB | recur result |"
sep = "|---|---:|---:|---|---:|---:|---:|---:|---|"
if prism_dir:
    head += " PRISM wall s | PRISM peak MB | PRISM result | PRISM / recur |"
    sep += "---:|---:|---|---:|"
print(head)
print(sep)
sys.stdout.flush()


def fmt(x, f="%.2f"):
    return f % x if isinstance(x, (int, float)) else "-"


for key, name, model, consts, prop in rows:
    if not os.path.exists(model):
        print("| %s | (missing: %s) |" % (name, model))
        continue
    timeout = row_timeout.get(key, args.timeout)
    r = recur_row(model, consts, prop, timeout)
    line = "| %s | %s | %s | `%s` | %s | %s | %s | %.0f | %s |" % (
        name, "{:,}".format(r["states"]) if r.get("states") is not None else "-",
        "{:,}".format(r["transitions"]) if r.get("transitions") is not None else "-", prop,
        fmt(r.get("build")), fmt(r.get("check")), fmt(r["wall"]), r["peak"], r["result"])
    if prism_dir and key in prism_skip:
        line += " - | - | (not run) | - |"
    elif prism_dir:
        p = prism_row(model, consts, prop, timeout)
        ratio = p["wall"] / r["wall"] if r["wall"] > 0 else 0
        line += " %s | %.0f | %s | %.1f |" % (fmt(p["wall"]), p["peak"], p["result"], ratio)
    print(line)
    sys.stdout.flush()
