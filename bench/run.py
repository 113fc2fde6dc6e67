#!/usr/bin/env python3
"""recur synth on every bundled example, exact method and grid method at g = 1..4.

Builds nothing: it runs a given recur binary once per (example, method) and prints one
markdown table per example with the states and transitions of M and M^sigma, the states the
exact search expanded, synthesis and verification time, energy, verdict, the exact method's
status and the run's peak memory (the child's maximum resident set, from wait4).

    bench/run.py --recur build/rel/src/cli/recur [--grids 1,2,3,4] [--limit 600] [EXAMPLE.yaml ...]

A run that exceeds --limit seconds (passed to recur as --timeout, and enforced by killing it
30 s later) or --memory-limit shows as "limit". See bench/README.md.
"""
import argparse
import glob
import json
import os
import signal
import subprocess
import sys
import tempfile
import time


TIME = "/usr/bin/time"  # GNU time: the peak resident set of recur alone (%M, KiB)


def run(cmd, limit):
    """Runs cmd; returns (exit code or None when killed, stdout, wall seconds, peak RSS MB)."""
    with tempfile.TemporaryFile() as out, tempfile.NamedTemporaryFile("r") as rss_file:
        # Without GNU time, wait4's ru_maxrss also counts the pages the forked child
        # shared with this Python process before exec (about 10 MB too much).
        use_time = os.access(TIME, os.X_OK)
        if use_time:
            cmd = [TIME, "-q", "-f", "%M", "-o", rss_file.name] + cmd
        t0 = time.monotonic()
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        deadline = t0 + limit + 30 if limit else None
        status, usage = None, None
        while True:
            pid, st, ru = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                status, usage = st, ru
                break
            if deadline and time.monotonic() > deadline:
                os.killpg(proc.pid, signal.SIGKILL)
                _, status, usage = os.wait4(proc.pid, 0)
                status = None
                break
            time.sleep(0.02)
        wall = time.monotonic() - t0
        proc.returncode = 0  # reaped above; keep Popen from waiting again
        out.seek(0)
        text = out.read().decode("utf-8", "replace")
        rss_kib = usage.ru_maxrss  # KiB on Linux
        if use_time and status is not None:
            lines = [ln for ln in rss_file.read().split("\n") if ln.strip().isdigit()]
            if lines:
                rss_kib = int(lines[-1])
    code = os.waitstatus_to_exitcode(status) if status is not None else None
    return code, text, wall, rss_kib / 1024.0


def cell(v):
    return "-" if v is None else str(v)


def secs(v):
    return "-" if v is None else f"{v:.2f}"


def row(recur, example, method, grid, limit, memory):
    cmd = [recur, "synth", example, "--json", "--quiet", "--method", method]
    if grid:
        cmd += ["--gridresolution", str(grid)]
    if limit:
        cmd += ["--timeout", str(limit)]
    if memory:
        cmd += ["--memory-limit", memory]
    code, text, wall, rss = run(cmd, limit)
    r = {"method": method if not grid else f"grid g={grid}", "exit": code, "wall": wall,
         "rss": rss}
    try:
        d = json.loads(text)
    except ValueError:
        r["verdict"] = "limit" if code in (4, None) else f"exit {code}"
        return r
    r["verdict"] = d.get("verdict")
    r["energy"] = d.get("energy")
    m, ms = d.get("model", {}), d.get("msigma", {})
    if m.get("states"):
        r["M"] = f'{m["states"]} / {m["transitions"]}'
    if ms.get("states"):
        r["Msigma"] = f'{ms["states"]} / {ms["transitions"]}'
    t = d.get("time_s", {})
    r["synth"], r["verify"] = t.get("synthesis"), t.get("verification")
    x = d.get("exact")
    if x:
        r["status"] = x["status"] + ("" if x["status"] != "feasible" else f' (lb {x["lower_bound"]})')
        r["expanded"] = x["states_expanded"]
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--recur", required=True, help="the recur binary")
    ap.add_argument("--grids", default="1,2,3,4", help="grid resolutions (default 1,2,3,4)")
    ap.add_argument("--limit", type=float, default=600, help="seconds per run (default 600)")
    ap.add_argument("--memory-limit", default="16g", help="recur --memory-limit (default 16g)")
    ap.add_argument("--no-grid", action="store_true", help="exact method only")
    ap.add_argument("examples", nargs="*", help="scenario files (default examples/*.yaml)")
    a = ap.parse_args()
    if not os.access(a.recur, os.X_OK):
        sys.exit(f"run.py: {a.recur} is not an executable (build recur first)")
    examples = a.examples or sorted(glob.glob("examples/*.yaml"))
    grids = [] if a.no_grid else [int(g) for g in a.grids.split(",") if g]
    cols = ["method", "M states / transitions", "M^sigma states / transitions",
            "exact: expanded", "synthesis s", "verification s", "energy", "verdict",
            "exact status", "peak RSS MB", "wall s"]
    for ex in examples:
        print(f"\n### {os.path.basename(ex)}\n")
        print("| " + " | ".join(cols) + " |")
        print("|" + " --- |" * len(cols))
        for method, grid in [("exact", None)] + [("grid", g) for g in grids]:
            r = row(a.recur, ex, method, grid, a.limit, a.memory_limit)
            print("| " + " | ".join([
                r["method"], cell(r.get("M")), cell(r.get("Msigma")), cell(r.get("expanded")),
                secs(r.get("synth")), secs(r.get("verify")), cell(r.get("energy")),
                cell(r.get("verdict")), cell(r.get("status")), f'{r["rss"]:.1f}',
                f'{r["wall"]:.2f}']) + " |", flush=True)


if __name__ == "__main__":
    main()
