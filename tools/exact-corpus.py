#!/usr/bin/env python3
"""Runs the DTMC/MDP cases of a corpus manifest with `recur check --exact --json` and counts
how many agree with PRISM's expected values exactly (as fractions), how many agree only to
the harness' tolerance (PRISM printed a rounded decimal), how many disagree, how many exit 3
(not supported in exact mode) and how many fail otherwise.

    python3 tools/exact-corpus.py --tool build/release/src/cli/recur \
        --manifest ../shared/prism-corpus/MANIFEST.tsv --root ../shared/prism-corpus [--verbose]

Standard library only. Exit 1 if some case disagrees.
"""
import argparse
import concurrent.futures
import csv
import fractions
import json
import os
import re
import subprocess
import sys


def frac(text):
    text = text.strip().lstrip("~")
    if re.fullmatch(r"[-+]?[0-9]+/[0-9]+", text):
        a, b = text.split("/")
        return fractions.Fraction(int(a), int(b))
    return fractions.Fraction(text)  # decimals and integers, exactly as written


def run(tool, root, row, timeout):
    cmd = [tool, "check", os.path.join(root, row["model"]), "--props", os.path.join(root, row["props"]),
           "--property", str(int(row["property"])), "--exact", "--json"]
    if row["constants"].strip():
        cmd += ["--const", row["constants"].strip()]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "error", "timeout"
    if p.returncode == 3:
        return "unsupported", (p.stderr.strip().splitlines() or [""])[-1]
    if p.returncode != 0:
        return ("error-expected" if row["expected"].startswith("Error") else "error"), \
            (p.stderr.strip().splitlines() or [""])[-1]
    res = json.loads(p.stdout)["results"][0]
    exp = row["expected"].strip()
    if exp.startswith("Error"):
        return "disagree", "expected an error, got %s" % json.dumps(res.get("value"))
    v = res.get("value")
    if exp.lower() in ("true", "false"):
        return ("exact" if v == (exp.lower() == "true") else "disagree"), "got %s" % json.dumps(v)
    if isinstance(v, bool) or v is None:
        return "disagree", "got %s" % json.dumps(v)
    if exp.lower() in ("infinity", "+infinity", "inf"):
        return ("exact" if v == "Infinity" else "disagree"), "got %s" % json.dumps(v)
    try:
        e = frac(exp)
        got = frac(str(v)) if not isinstance(v, float) else fractions.Fraction(v)
    except (ValueError, ZeroDivisionError):
        return "disagree", "cannot compare %s with %s" % (exp, json.dumps(v))
    if got == e:
        return "exact", ""
    if abs(got - e) <= max(fractions.Fraction(1, 10**12), abs(e) * fractions.Fraction(1, 10**5)):
        return "close", "expected %s, got %s (PRISM's value is rounded)" % (exp, v)
    return "disagree", "expected %s, got %s" % (exp, v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tool", required=True)
    ap.add_argument("--manifest", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--verbose", action="store_true")
    a = ap.parse_args()
    with open(a.manifest, newline="", encoding="utf-8") as f:
        rows = [r for r in csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE)
                if r.get("type") in ("dtmc", "mdp")]
    counts = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
        outs = list(ex.map(lambda r: run(a.tool, a.root, r, a.timeout), rows))
    for row, (status, detail) in zip(rows, outs):
        counts[status] = counts.get(status, 0) + 1
        if status in ("disagree", "error") or (a.verbose and status != "exact"):
            print("%s: %s #%s %s: %s" % (status, row["model"], row["property"], row.get("property_text", ""), detail))
    print("exact-corpus: %d dtmc/mdp cases: %s" % (len(rows), ", ".join("%d %s" % (n, k) for k, n in sorted(counts.items()))))
    return 1 if counts.get("disagree") else 0


if __name__ == "__main__":
    sys.exit(main())
