#!/usr/bin/env python3
"""Bench of recur synth on generated buildings (tools/generate-building.py) and the examples:
the exact search against --method auto (exact search first where it is small, else the
large-scale method) under --timeout budgets. One markdown table: building size, method,
budget, time to the first verified schedule, energy, lower bound, gap, peak memory, wall.

  bench/large_scale.py --tool build/release/src/cli/recur                 # the full table
  bench/large_scale.py --tool ... --sizes 16x2x24,60x6x96 --budgets 10 --methods auto

"Time to first schedule" is the large-scale method's first schedule that passed its own
check (the JSON's exact.large_scale.first_schedule_s); for the exact search, whose JSON has no
such time, it is the synthesis time when a schedule came out. Every reported schedule went
through recur's verification (simulator and M^sigma). Measure on a quiet machine: 2 cores.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SIZES = "16x2x24,24x3x24,40x4x48,60x6x96,120x10x96,200x20x96"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--sizes", default=DEFAULT_SIZES, help="rooms x robots x period, comma separated")
    ap.add_argument("--budgets", default="10,60")
    ap.add_argument("--methods", default="exact,auto")
    ap.add_argument("--layout", default="corridor")
    ap.add_argument("--seed", default="1")
    ap.add_argument("--examples", action="store_true", help="also every examples/*.yaml")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        cases = []
        for size in a.sizes.split(","):
            if not size:
                continue
            rooms, robots, period = size.split("x")
            path = os.path.join(tmp, f"{a.layout}-{size}.yaml")
            text = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "generate-building.py"),
                                   a.layout, "--rooms", rooms, "--robots", robots, "--period", period,
                                   "--seed", a.seed], check=True, capture_output=True, text=True).stdout
            with open(path, "w") as f:
                f.write(text)
            cases.append((f"{a.layout} {rooms} rooms, {robots} robots, T={period}", path))
        if a.examples:
            for name in sorted(os.listdir(os.path.join(ROOT, "examples"))):
                if name.endswith(".yaml"):
                    cases.append((name, os.path.join(ROOT, "examples", name)))
        print("| building | method | budget s | first schedule s | energy | lower bound | gap | status | peak RSS MB | wall s |")
        print("| --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: |")
        for label, path in cases:
            for method in a.methods.split(","):
                for budget in a.budgets.split(","):
                    # GNU time's %M: the peak resident set of this run alone
                    cmd = ["/usr/bin/time", "-f", "%M", a.tool, "synth", path, "--method", method,
                           "--timeout", budget, "--json", "--quiet"]
                    t0 = time.monotonic()
                    p = subprocess.run(cmd, capture_output=True, text=True)
                    wall = time.monotonic() - t0
                    rss = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
                    rss_mb = f"{int(rss) / 1024:.0f}" if rss.isdigit() else "?"
                    try:
                        doc = json.loads(p.stdout)
                    except json.JSONDecodeError:
                        doc = None
                    if not doc:
                        print(f"| {label} | {method} | {budget} | - | - | - | - | exit {p.returncode} | {rss_mb} | {wall:.1f} |")
                        continue
                    x = doc.get("exact") or {}
                    ls = x.get("large_scale") or {}
                    first = ls.get("first_schedule_s")
                    if first is None and doc.get("energy") is not None:
                        first = doc["time_s"]["synthesis"]
                    first_s = f"{first:.2f}" if first is not None else "-"
                    energy = doc.get("energy")
                    lb = doc.get("lower_bound")
                    gap = doc.get("gap")
                    gap_s = f"{100 * gap:.1f}%" if gap is not None else "-"
                    used = doc.get("method", method)
                    print(f"| {label} | {method} ({used}) | {budget} | {first_s} | {energy if energy is not None else '-'} | "
                          f"{lb if lb is not None else '-'} | {gap_s} | {x.get('status', doc.get('verdict'))} | {rss_mb} | {wall:.1f} |",
                          flush=True)


if __name__ == "__main__":
    main()
