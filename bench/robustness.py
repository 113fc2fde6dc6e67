#!/usr/bin/env python3
"""Energy against violation probability for synth --margin 0..3 (docs/robustness.md).

For each scenario and margin K: `recur synth SCENARIO --margin K --json --out DIR`, then
`recur robustness SCENARIO --schedule DIR/schedule.csv --json` under the scenario's own
disturbances. Prints one markdown table: margin, energy, the search's status, the nominal
slack of rooms and batteries, and the probability within one period of a safety violation
(MOVE, BC, CT, UT), of a CT violation in some room, and of any violation.

usage: bench/robustness.py --tool build/release/src/cli/recur [--timeout S] [--margins 0:3]
       [--lock FILE] [SCENARIO.yaml ...]          (default examples/school-disturbed.yaml)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


LOCK = []


def run(cmd):
    p = subprocess.run(LOCK + cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def fmt(e, method):
    if e is None:
        return "-"
    if method == "exact":
        return "%.4f" % e["value"]
    return "%.4f [%.4f, %.4f]" % (e["value"], e["lower"], e["upper"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", default="build/release/src/cli/recur")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--margins", default="0:3")
    ap.add_argument("--samples", type=int, default=100000)
    ap.add_argument("--lock", help="run each command under flock LOCKFILE (a shared machine)")
    ap.add_argument("scenarios", nargs="*")
    a = ap.parse_args()
    if a.lock:
        LOCK.extend(["flock", a.lock])
    lo, hi = (int(x) for x in a.margins.split(":"))
    scenarios = a.scenarios or ["examples/school-disturbed.yaml"]
    print("| scenario | margin | energy | search | room slack | battery slack | method | "
          "P(safety violation) | P(CT in some room) | P(any violation) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for sc in scenarios:
        for k in range(lo, hi + 1):
            with tempfile.TemporaryDirectory() as d:
                rc, out, err = run([a.tool, "synth", sc, "--margin", str(k), "--json", "--quiet",
                                    "--timeout", str(a.timeout), "--out", d])
                name = os.path.basename(sc)
                try:
                    s = json.loads(out)
                except ValueError:
                    print("| %s | %d | - | error (exit %d): %s | | | | | | |"
                          % (name, k, rc, err.strip().splitlines()[0] if err.strip() else ""))
                    continue
                if s.get("energy") is None:
                    print("| %s | %d | - | %s | | | | | | |" % (name, k, s["verdict"]))
                    continue
                rob = s.get("robustness", {})
                status = s.get("exact", {}).get("status", "")
                if status == "feasible":
                    status += " (lower bound %s)" % s.get("lower_bound")
                rc, out, err = run([a.tool, "robustness", sc, "--schedule",
                                    os.path.join(d, "schedule.csv"), "--json",
                                    "--samples", str(a.samples)])
                if rc != 0:
                    print("| %s | %d | %s | %s | robustness failed: %s |" % (name, k, s["energy"], status, err.strip()))
                    continue
                r = json.loads(out)
                req = {(q["id"], q["subject"]): q["first_period"] for q in r["requirements"]}
                ct = None
                # P(CT in some room) is not a union of the rooms' events; the largest one is a
                # lower bound, the sum an upper bound. Print the largest.
                cts = [q["first_period"] for q in r["requirements"] if q["id"] == "CT"]
                if cts:
                    ct = max(cts, key=lambda e: e["value"])
                print("| %s | %d | %s | %s | %s | %s | %s | %s | max %s | %s |" % (
                    name, k, s["energy"], status, rob.get("room_slack"), rob.get("battery_slack"),
                    r["method"], fmt(req[("safety", "all")], r["method"]), fmt(ct, r["method"]),
                    fmt(req[("any", "all")], r["method"])))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
