#!/usr/bin/env python3
"""End-to-end tests of `recur sweep`, `recur sweep-merge` and `recur report` on a reduced grid of
the paper's reduced building (12 points): a sweep killed with SIGKILL halfway and rerun gives the
results of an uninterrupted run; three shards merged give the same files as one run; a report
on a synth folder and on a sweep folder writes every file; a report on a synth --objective
pareto folder draws the front.

usage: sweep_cli_test.py RECUR SOURCE_DIR WORK_DIR [kill|shard|report|pareto|regions]..."""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

RECUR, SRC, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
WHICH = sys.argv[4:] or ["kill", "shard", "report", "pareto", "regions"]
SCENARIO = os.path.join(SRC, "examples", "reduced.yaml")
GRID = ["--grid", "1:2", "--a-bit", "10,316", "--pr", "0.04,0.1,0.16"]
POINTS = 12
TIME_COLUMNS = {"synthesis_s", "verification_s", "wall_s"}


def run(args, **kw):
    p = subprocess.run([RECUR] + args, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        sys.exit(f"FAIL: recur {' '.join(args)} exited {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def fresh(name):
    d = os.path.join(WORK, name)
    shutil.rmtree(d, ignore_errors=True)
    return d


def csv_without_times(path):
    lines = open(path).read().splitlines()
    header = lines[0].split(",")
    keep = [i for i, h in enumerate(header) if h not in TIME_COLUMNS]
    out = []
    for line in lines:
        # The time columns precede the quoted ones (failing, schedule, message): split safely.
        cells = line.split(",")
        out.append(",".join(cells[i] for i in keep if i < 15) + "," + ",".join(cells[18:]))
    return out


def jsonl_without_times(path):
    out = []
    for line in open(path).read().splitlines():
        d = json.loads(line)
        d.pop("time_s")
        out.append(d)
    return out


def same_results(a, b, what):
    for name in ["results.csv", "results.jsonl", "summary.md", "summary.json", "sweep.json",
                 "scenario.yaml"]:
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        if name == "results.csv":
            ok = csv_without_times(pa) == csv_without_times(pb)
        elif name == "results.jsonl":
            ok = jsonl_without_times(pa) == jsonl_without_times(pb)
        else:
            ok = open(pa).read() == open(pb).read()
        if not ok:
            sys.exit(f"FAIL: {what}: {name} differs between {a} and {b}")
    print(f"ok: {what}")


_reference = []


def reference():
    """An uninterrupted run of the grid, made once per invocation (never reused from an earlier
    build's run)."""
    d = os.path.join(WORK, "reference")
    if not _reference:
        shutil.rmtree(d, ignore_errors=True)
        run(["sweep", SCENARIO, *GRID, "--out", d, "--quiet"])
        _reference.append(d)
    n = len(open(os.path.join(d, "results.jsonl")).read().splitlines())
    if n != POINTS:
        sys.exit(f"FAIL: the reference sweep has {n} results, not {POINTS}")
    return d


def test_kill():
    ref = reference()
    d = fresh("killed")
    # --jobs 1 so that the points finish one by one; kill once a third of them are done.
    p = subprocess.Popen([RECUR, "sweep", SCENARIO, *GRID, "--out", d, "--quiet", "--jobs", "1"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    journal = os.path.join(d, "results.jsonl")
    deadline = time.time() + 50
    while time.time() < deadline and p.poll() is None:
        if os.path.exists(journal) and len(open(journal).read().splitlines()) >= POINTS // 3:
            break
        time.sleep(0.02)
    if p.poll() is not None:
        sys.exit("FAIL: the sweep finished before it could be killed; use a larger grid")
    p.send_signal(signal.SIGKILL)
    p.wait()
    done = len(open(journal).read().splitlines())
    if not 0 < done < POINTS:
        sys.exit(f"FAIL: after the kill the journal has {done} lines")
    # A torn write (as from a full disk or a kill mid-write): half a record, no newline.
    with open(journal, "a") as f:
        f.write('{"key": "g=2 a_bit=10 pr=0.1", "grid": 2, "a_b')
    r = run(["sweep", SCENARIO, *GRID, "--out", d, "--jobs", "2"])
    if "incomplete record" not in r.stderr:
        sys.exit("FAIL: the rerun did not report the torn record:\n" + r.stderr)
    if f"{POINTS} of {POINTS} points done" not in r.stdout:
        sys.exit("FAIL: the rerun did not finish:\n" + r.stdout)
    if f"{done} resumed" not in r.stdout:
        sys.exit(f"FAIL: the rerun did not resume the {done} points done:\n" + r.stdout)
    same_results(ref, d, f"killed after {done} of {POINTS} points and rerun")
    # A second rerun has nothing to do and changes nothing.
    r = run(["sweep", SCENARIO, *GRID, "--out", d])
    if "ran 0 point(s)" not in r.stdout:
        sys.exit("FAIL: a rerun of a finished sweep ran points again:\n" + r.stdout)
    same_results(ref, d, "rerun of a finished sweep")


def test_shard():
    ref = reference()
    dirs = []
    for i in (1, 2, 3):
        d = fresh(f"shard{i}")
        run(["sweep", SCENARIO, *GRID, "--out", d, "--quiet", "--shard", f"{i}/3"])
        dirs.append(d)
    sizes = [len(open(os.path.join(d, "results.jsonl")).read().splitlines()) for d in dirs]
    if sum(sizes) != POINTS or min(sizes) == 0:
        sys.exit(f"FAIL: the shards hold {sizes} points")
    merged = fresh("merged")
    run(["sweep-merge", *dirs, "--out", merged, "--quiet"])
    same_results(ref, merged, f"3 shards ({sizes} points) merged")
    # Merging a folder of another sweep is refused.
    other = fresh("other")
    run(["sweep", SCENARIO, "--grid", "1", "--a-bit", "10", "--pr", "0.1", "--out", other,
         "--quiet"])
    p = subprocess.run([RECUR, "sweep-merge", dirs[0], other, "--out", fresh("bad")],
                       capture_output=True, text=True)
    if p.returncode != 2 or "another sweep" not in p.stderr:
        sys.exit(f"FAIL: merging different sweeps: exit {p.returncode}\n{p.stderr}")
    print("ok: merging different sweeps is refused")


def expect_files(folder, names):
    for n in names:
        path = os.path.join(folder, n)
        if not os.path.exists(path) or os.path.getsize(path) == 0:
            sys.exit(f"FAIL: {path} is missing or empty")
    html = open(os.path.join(folder, "index.html")).read()
    if "http://" in html or "https://" in html:
        sys.exit("FAIL: the page refers to the network")
    print(f"ok: report in {folder}: {len(names)} files")


STRATEGY_FILES = [f"{p}.{e}" for p in ("building", "schedule") for e in ("svg", "png", "csv")] + \
    ["building.dot", "schedule.gp", "verdicts.csv", "index.html"]


def test_report():
    synth = fresh("synth")
    p = subprocess.run([RECUR, "synth", SCENARIO, "--method", "grid", "--out", synth, "--quiet"],
                       capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"FAIL: synth exited {p.returncode}: {p.stderr}")
    out = json.loads(run(["report", synth, "--json"]).stdout)
    expect_files(os.path.join(synth, "report"), STRATEGY_FILES)
    if len(out["files"]) != len(STRATEGY_FILES):
        sys.exit(f"FAIL: report --json lists {out['files']}")
    ref = reference()
    target = fresh("sweep-report")
    run(["report", ref, "--out", target, "--quiet"])
    expect_files(target, STRATEGY_FILES + ["study.svg", "study.png", "study.csv", "study.gp"])
    # Without a scenario beside the results the report says why (exit 2).
    bare = fresh("bare")
    os.makedirs(bare)
    p = subprocess.run([RECUR, "report", bare], capture_output=True, text=True)
    if p.returncode != 2 or "scenario.yaml" not in p.stderr:
        sys.exit(f"FAIL: report on an empty folder: exit {p.returncode}\n{p.stderr}")
    # Without gnuplot on PATH: exit 3 naming the package.
    env = dict(os.environ, PATH="/nonexistent")
    p = subprocess.run([RECUR, "report", ref, "--out", fresh("nopath")], capture_output=True,
                       text=True, env=env)
    if p.returncode != 3 or "gnuplot-nox" not in p.stderr:
        sys.exit(f"FAIL: report without gnuplot: exit {p.returncode}\n{p.stderr}")
    print("ok: missing folder contents and missing tools are reported")


PARETO_FILES = ["pareto.svg", "pareto.png", "pareto.csv", "pareto.gp"]


def pareto_report(scenario, name):
    """synth --objective pareto then report: the front's files, its rows, the page's figure."""
    synth = fresh(name)
    run(["synth", scenario, "--objective", "pareto", "--out", synth, "--quiet"])
    front = json.load(open(os.path.join(synth, "verdicts.json")))["exact"]["pareto"]["points"]
    out = json.loads(run(["report", synth, "--json"]).stdout)
    folder = os.path.join(synth, "report")
    expect_files(folder, STRATEGY_FILES + PARETO_FILES)
    if len(out["files"]) != len(STRATEGY_FILES) + len(PARETO_FILES):
        sys.exit(f"FAIL: report --json lists {out['files']}")
    rows = open(os.path.join(folder, "pareto.csv")).read().splitlines()
    if rows[0] != "worst_contamination,energy,status,verdict,chosen":
        sys.exit(f"FAIL: pareto.csv header {rows[0]}")
    points = [r.split(",") for r in rows[1:]]
    if [(int(p[0]), int(p[1])) for p in points] != \
            [(p["worst_contamination"], p["energy"]) for p in front]:
        sys.exit(f"FAIL: pareto.csv {rows[1:]} is not the front of verdicts.json {front}")
    # The chosen point (--objective pareto: the least-energy one, first) is the one shown.
    if [p[4] for p in points] != ["1"] + ["0"] * (len(points) - 1):
        sys.exit(f"FAIL: pareto.csv marks {[p[4] for p in points]} as chosen")
    if "with steps" not in open(os.path.join(folder, "pareto.gp")).read():
        sys.exit("FAIL: pareto.gp does not join the points as a step line")
    html = open(os.path.join(folder, "index.html")).read()
    for needle in ['<figure id="pareto">', 'href="pareto.csv"', 'href="pareto.svg"',
                   "data:image/svg+xml;base64,"]:
        if needle not in html:
            sys.exit(f"FAIL: index.html lacks {needle}")
    if html.count("<figure ") != 3:
        sys.exit(f"FAIL: index.html has {html.count('<figure ')} figures, not 3")
    print(f"ok: Pareto plot of {os.path.basename(scenario)}: {len(points)} point(s)")
    return len(points)


def test_pareto():
    # The bundled reduced building has a one-point front; with thresholds 14 it has two
    # (worst contamination 12 at energy 40, 11 at 53), which the step line joins.
    pareto_report(SCENARIO, "pareto-reduced")
    wider = os.path.join(fresh("pareto-wider-scenario"), "reduced-14.yaml")
    os.makedirs(os.path.dirname(wider))
    open(wider, "w").write(open(SCENARIO).read().replace("threshold: 12", "threshold: 14"))
    if pareto_report(wider, "pareto-wider") < 2:
        sys.exit("FAIL: the wider reduced building's front has fewer than two points")
    # A synth folder without a front (the energy objective) has no Pareto plot.
    synth = fresh("pareto-none")
    run(["synth", SCENARIO, "--out", synth, "--quiet"])
    run(["report", synth, "--quiet"])
    if os.path.exists(os.path.join(synth, "report", "pareto.csv")):
        sys.exit("FAIL: a report without a front drew one")
    print("ok: no Pareto plot without a front")


def test_regions():
    """The paper's finding on examples/reduced-study.yaml: low a_bit and pr give incorrect,
    middle ones correct, high ones recurrent strategies (a 3 x 3 corner of its study at g = 1),
    and the summary marks the least-energy recurrent point, which lies on the border."""
    study = os.path.join(SRC, "examples", "reduced-study.yaml")
    d = fresh("regions")
    run(["sweep", study, "--grid", "1", "--a-bit", "1,10,1000", "--pr", "0.02,0.06,0.16",
         "--out", d, "--quiet"])
    summary = json.load(open(os.path.join(d, "summary.json")))["grids"][0]
    counts = summary["counts"]
    if not all(counts[c] > 0 for c in ("incorrect", "correct", "recurrent")):
        sys.exit(f"FAIL: the study does not show the three regions: {counts}")
    best = summary["best"]
    if (best["a_bit"], best["pr"]) not in {(b["a_bit"], b["pr"]) for b in summary["border"]}:
        sys.exit(f"FAIL: the least-energy recurrent point {best} is not on the border")
    print(f"ok: three regions {counts}, least energy {best['energy']} on the border")


os.makedirs(WORK, exist_ok=True)
for name in WHICH:
    {"kill": test_kill, "shard": test_shard, "report": test_report, "pareto": test_pareto,
     "regions": test_regions}[name]()
