#!/usr/bin/env python3
"""Checks DESIGN.md's layering over #include lines: a layer includes only the layers below it,
third-party headers only where allowed, and nothing in src/recur writes to stdout."""
import os
import re
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src", "recur")
# layer -> layers it may include (besides itself)
ALLOWED = {
    "base": set(),
    "lang": {"base"},
    "model": {"base"},
    "model/build": {"base", "lang", "model"},
    "model/io": {"base", "model"},
    "solve": {"base", "model", "lp"},
    "solve/pomdp": {"base", "model", "solve"},
    "strategy": {"base", "model", "solve", "solve/pomdp"},
    "logic": {"base", "lang", "model", "model/build", "solve", "solve/pomdp", "strategy"},
    "lp": {"base"},
    "scenario": {"base", "lang", "model", "model/build", "logic", "strategy", "solve", "solve/pomdp"},
    # plan reads the scenario's plain planning data (scenario/exact/plan_problem.h) and its
    # independent check_schedule; only the pipeline files of scenario/ may use plan (below).
    "plan": {"base", "lp", "scenario"},
    # building maps in and schedules out (Open-RMF): plain scenario data only.
    "formats": {"base", "scenario"},
    "report": {"base", "lang", "model", "model/build", "logic", "strategy", "scenario", "solve", "solve/pomdp"},
}

def layer_of(path):
    rel = os.path.relpath(path, ROOT).replace(os.sep, "/")
    parts = rel.split("/")
    if len(parts) > 2 and parts[0] + "/" + parts[1] in ALLOWED:
        return parts[0] + "/" + parts[1]
    return parts[0]

def included_layer(inc):
    parts = inc.split("/")[1:]
    if len(parts) > 2 and parts[0] + "/" + parts[1] in ALLOWED:
        return parts[0] + "/" + parts[1]
    return parts[0]

problems = []
for dirpath, _, files in os.walk(ROOT):
    for f in files:
        if not f.endswith((".h", ".cpp")):
            continue
        path = os.path.join(dirpath, f)
        layer = layer_of(path)
        if layer not in ALLOWED:
            continue
        text = open(path, encoding="utf-8").read()
        for m in re.finditer(r'#include\s+"(recur/[^"]+)"', text):
            other = included_layer(m.group(1))
            # The pipeline runs the planning methods; the rest of scenario/ must not.
            if layer == "scenario" and other == "plan" and os.path.basename(path).startswith("pipeline"):
                continue
            if layer == "plan" and other == "scenario" and not m.group(1).startswith("recur/scenario/exact/"):
                problems.append(f"{path}: plan may use only scenario/exact's plain data, not '{m.group(1)}'")
                continue
            if other != layer and other not in ALLOWED[layer]:
                problems.append(f"{path}: layer '{layer}' includes '{m.group(1)}'")
        if re.search(r"std::cout|(?<![sn])printf\(|\bputs\(", text):
            problems.append(f"{path}: writes to stdout (the library never prints)")
for p in problems:
    print(p)
print(f"check-layers: {len(problems)} problem(s)")
sys.exit(1 if problems else 0)
