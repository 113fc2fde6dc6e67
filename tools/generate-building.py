#!/usr/bin/env python3
"""Writes a recur scenario (format 1) of a generated building, feasible by construction.

Layouts (K robots, each with its own charger and its own part of the offices):
  corridor  wing i: charger Ci on hall segment Hi; the wing's offices are a row of
            connecting rooms whose two ends open onto Hi; the segments H1..HK form the main
            hall. Robot Bi's patrol: Ci, Hi, the offices in a row, Hi, Ci.
  ward      all offices form one long row of connecting rooms, cut into K parts; charger
            Ci opens onto the first and the last office of part i. Patrol: Ci, the part's
            offices, Ci.

Why feasible: robot Bi alone patrols its part in a tour of L steps (L - 1 of them off the
charger), recharges for ceil((L - 1) * discharge / charge) steps and starts again, so every
place of its part holds a robot at least every cycle = tour + recharge steps; the period
holds at least one cycle (the generator refuses parts too large for it). Capacities are
(L - 1) * discharge + 1 + a seeded margin, so a tour never empties a battery; thresholds are
rate * slack * cycle + 1, and with slack >= 2 the patrol keeps every room below its
threshold even across the end of the period, where the robot may wait on its charger for
less than a cycle. This argument holds without use windows (`--windows 0`); windows are
short (at most a third of a cycle) and usually leave a schedule, but the generator does not
prove it.

Example: tools/generate-building.py corridor --rooms 60 --robots 6 --period 96 --seed 1
"""
import argparse
import math
import random
import sys


def clock(minutes):
    minutes %= 24 * 60
    return f"{minutes // 60:02d}:{minutes % 60:02d}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("layout", choices=["corridor", "ward"])
    ap.add_argument("--rooms", type=int, required=True, help="offices (rooms to keep clean)")
    ap.add_argument("--robots", type=int, required=True)
    ap.add_argument("--period", type=int, default=24, help="T, in steps")
    ap.add_argument("--step", default=None, help="step length (Nm or Nh); default 24h/T")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--slack", type=float, default=2.0,
                    help="threshold = rate * slack * cycle + 1 (>= 2 keeps it feasible)")
    ap.add_argument("--windows", type=float, default=0.25,
                    help="share of offices with a use window (0: none)")
    ap.add_argument("--omega", choices=["auto", "full"], default="auto",
                    help="robot omega: auto (recur chooses) or the capacity")
    ap.add_argument("--name", default=None)
    a = ap.parse_args()
    if a.rooms < a.robots or a.robots < 1 or a.period < 4:
        sys.exit("generate-building: need rooms >= robots >= 1 and period >= 4")
    rnd = random.Random(a.seed)
    if a.step:
        step_min = int(a.step[:-1]) * (60 if a.step.endswith("h") else 1)
    else:
        step_min = max(1, (24 * 60) // a.period)
    step_text = f"{step_min // 60}h" if step_min % 60 == 0 else f"{step_min}m"

    per = [a.rooms // a.robots + (1 if i < a.rooms % a.robots else 0) for i in range(a.robots)]
    rooms, chargers, doors, robots, windows = [], [], [], [], {}
    office = 0
    parts = []
    for i in range(a.robots):
        names = []
        for _ in range(per[i]):
            office += 1
            names.append(f"R{office}")
        parts.append(names)
    for i, names in enumerate(parts):
        c = f"C{i + 1}"
        chargers.append(c)
        own = list(names)  # the places robot Bi keeps
        for x, y in zip(names, names[1:]):
            doors.append((x, y))
        if a.layout == "corridor":
            h = f"H{i + 1}"
            own.append(h)
            doors += [(c, h), (h, names[0])]
            if len(names) > 1:
                doors.append((names[-1], h))
            if i:
                doors.append((f"H{i}", h))
            tour = len(names) + 3 if len(names) > 1 else 4
        else:
            doors.append((c, names[0]))
            if len(names) > 1:
                doors.append((names[-1], c))
            if i:
                doors.append((parts[i - 1][-1], names[0]))
            tour = len(names) + 1 if len(names) > 1 else 2
        discharge = 1
        charge = rnd.choice([2, 3, 4])
        off = tour - 1
        capacity = off * discharge + 1 + rnd.randint(0, 2)
        cycle = tour + math.ceil(off * discharge / charge)
        if cycle > a.period:
            sys.exit(f"generate-building: part {i + 1} ({len(names)} offices) needs a cycle of "
                     f"{cycle} steps, longer than the period {a.period}; use more robots")
        for r in own:
            rate = 1 if r.startswith("H") else rnd.choice([1, 1, 2])
            rooms.append((r, rate, int(rate * a.slack * cycle) + 1))
            if r.startswith("R") and a.windows > 0 and rnd.random() < a.windows:
                length = rnd.randint(1, max(1, cycle // 3))
                start = rnd.randint(1, a.period - length - 1)
                windows[r] = (start, length)
        robots.append((f"B{i + 1}", c, capacity, charge, discharge))

    name = a.name or f"{a.layout}-{a.rooms}r-{a.robots}b-T{a.period}-s{a.seed}"
    out = [f"# Generated by tools/generate-building.py {' '.join(sys.argv[1:])}",
           "format: 1", f"name: {name}", "time:", f"  step: {step_text}",
           f"  period: {a.period}", '  start: "00:00"', "building:",
           f"  chargers: [{', '.join(chargers)}]", "  rooms:"]
    # pr: the grid method's flag probabilities must sum to at most 1; spread 0.9 evenly.
    pr = 0.9 / len(rooms)
    for r, rate, thr in rooms:
        out.append(f"    {r}: {{rate: {rate}, threshold: {thr}, pr: {pr:.6f}}}")
    out.append("  doors:")
    for x, y in doors:
        out.append(f"    - [{x}, {y}]")
    out.append("robots:")
    for b, c, cap, ch, dis in robots:
        om = f", omega: {cap}" if a.omega == "full" else ""
        out.append(f"  {b}: {{start: {c}, capacity: {cap}, charge: {ch}, discharge: {dis}{om}}}")
    if windows:
        out.append("timetable:")
        for r, (s, length) in sorted(windows.items(), key=lambda kv: int(kv[0][1:])):
            out.append(f'  {r}: ["{clock(s * step_min)}-{clock((s + length) * step_min)}"]')
    try:
        print("\n".join(out))
    except BrokenPipeError:
        pass


if __name__ == "__main__":
    main()
