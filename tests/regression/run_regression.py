#!/usr/bin/env python3
"""Regression tests in PRISM's // RESULT: format for recur's own models: every *.props file
here belongs to the model whose name it starts with; each property's expected value is the
RESULT line in the comment block directly above it. Usage: run_regression.py RECUR"""
import glob
import json
import math
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
tool = sys.argv[1]
failures = checked = 0
for props in sorted(glob.glob(os.path.join(here, "*.props"))):
    model = props[: -len(".props")]
    lines = open(props).read().split("\n")
    expected, comment, index = [], [], 0
    for line in lines:
        t = line.strip()
        if t.startswith("//"):
            comment.append(t)
            continue
        if not t:
            comment = []
            continue
        index += 1
        m = None
        for c in comment:
            m = re.search(r"RESULT[ \t]*:[ \t]*([^ \t]+)", c) or m
        if m:
            expected.append((index, m.group(1), t))
        comment = []
    for n, want, text in expected:
        checked += 1
        p = subprocess.run([tool, "check", model, "--props", props, "--property", str(n), "--json"],
                           capture_output=True, text=True)
        if p.returncode != 0:
            failures += 1
            print("FAIL %s #%d %s: exit %d: %s" % (os.path.basename(props), n, text, p.returncode, p.stderr.strip()[:200]))
            continue
        res = json.loads(p.stdout)["results"][0]
        got = res["value"]
        ok = False
        if want in ("true", "false"):
            ok = got is (want == "true")
        elif want.startswith("["):
            lo, hi = (float(x) for x in want.strip("[]").split(","))
            ok = isinstance(got, dict) and abs(got["lower"] - lo) <= 1e-6 * abs(lo) and abs(got["upper"] - hi) <= 1e-6 * abs(hi)
        elif want == "Infinity":
            ok = got == "Infinity"
        else:
            a, _, b = want.partition("/")
            x = float(a) / float(b) if b else float(a)
            ok = isinstance(got, (int, float)) and not isinstance(got, bool) and abs(got - x) <= max(1e-6 * abs(x), 1e-9)
            # A certified result (issue 11) must also enclose the expected value (up to the
            # rounding of the decimal RESULT itself).
            if ok and "lower" in res:
                slack = 1e-15 * abs(x)
                ok = res["lower"] - slack <= x <= res["upper"] + slack
        if not ok:
            failures += 1
            print("FAIL %s #%d %s: expected %s, got %s" % (os.path.basename(props), n, text, want, json.dumps(got)))
print("regression: %d checked, %d failed" % (checked, failures))
sys.exit(1 if failures or not checked else 0)
