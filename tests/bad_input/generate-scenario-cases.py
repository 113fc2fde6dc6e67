#!/usr/bin/env python3
"""Writes the scenario cases of the malformed-input corpus: cases/scen_*.yaml (one edit each
to a valid scenario, read by `recur model`, which stops at the first bad file before it needs
--out) and cases/sched_*.csv (bad schedules for the valid cases/base.yml, read by
`recur verify --schedule`, which stops before it checks anything). It prints the cases.tsv
lines with the first stderr line recur gives today (RECUR=path/to/recur), to be reviewed
before they go into cases.tsv. Run from tests/bad_input/."""
import os
import subprocess
import sys

BASE = """format: 1
name: bad-input base
time: {step: 1h, period: 6}
building:
  chargers: [C1, C2]
  rooms:
    R1: {rate: 1, threshold: 12}
    R2: {rate: 1, threshold: 12, pr: 0.1}
  doors:
    - [C1, R1]
    - [R1, R2]
    - [R2, C2]
robots:
  B1: {start: C1, capacity: 8, charge: 2}
timetable:
  R1: ["02:00-03:00"]
synthesis: {a_lot: 1e7, a_bit: 316, grid: 2}
"""


def edit(old, new):
    assert BASE.count(old) == 1, old
    return BASE.replace(old, new)


ROBOT = "  B1: {start: C1, capacity: 8, charge: 2}\n"
scenarios = {
    # found by scenario_fuzzer: a quote in a robot name broke the property names of M^sigma
    "robot_name_quote": edit(ROBOT, '  \'B"1\': {start: C1, capacity: 8, charge: 2}\n'),
    # YAML itself
    "yaml_unclosed_flow": edit("[C1, C2]", "[C1, C2"),
    "yaml_tab_indent": edit("  rooms:\n", "\trooms:\n"),
    "yaml_undefined_anchor": edit("R1: {rate: 1, threshold: 12}", "R1: *room"),
    "yaml_deep_nesting": edit("name: bad-input base", "name: " + "[" * 3000 + "]" * 3000),
    "yaml_nul_byte": edit("name: bad-input base", "name: bad\0input"),
    "yaml_two_documents": BASE + "---\n" + BASE,
    "not_a_map": "- format: 1\n- time: {step: 1h}\n",
    "empty_file": "",
    "key_not_a_name": edit("synthesis:", "? [a, b]\n: 1\nsynthesis:"),
    "unknown_key_did_you_mean": edit("timetable:", "timetabel:"),
    "unknown_room_key": edit("R1: {rate: 1, threshold: 12}", "R1: {rate: 1, treshold: 12}"),
    "duplicate_key": edit("synthesis:", "time: {step: 1h}\nsynthesis:"),
    "missing_format": edit("format: 1\n", ""),
    "unsupported_format": edit("format: 1", "format: 2"),
    "missing_building": BASE[:BASE.index("building:")] + BASE[BASE.index("robots:"):],
    "missing_robots": edit(ROBOT, "").replace("robots:\n", ""),
    "empty_value_at_key": edit("capacity: 8, charge: 2}", "charge: 2,\n       capacity: }"),
    # names
    "name_not_a_name": edit("name: bad-input base", "name: [a, b]"),
    "name_line_break": edit("name: bad-input base", 'name: "bad\\ninput"'),
    "room_name_comma": edit("    R2: {rate: 1, threshold: 12, pr: 0.1}",
                            '    "R2,west": {rate: 1, threshold: 12, pr: 0.1}'),
    "robot_name_spaces": edit("  B1: {", '  " B1": {'),
    "charger_not_a_name": edit("[C1, C2]", "[C1, [C2]]"),
    "duplicate_place": edit("R2: {rate", "C2: {rate"),
    "duplicate_robot": edit(ROBOT, ROBOT + "  B1: {start: C2, capacity: 8, charge: 2}\n"),
    # time
    "time_not_a_map": edit("time: {step: 1h, period: 6}", "time: 6h"),
    "bad_duration": edit("step: 1h", "step: 1x"),
    "period_not_integer": edit("period: 6", "period: six"),
    "period_too_short": edit("period: 6", "period: 1"),
    "period_too_long": edit("period: 6", "period: 200000"),
    "bad_start_time": edit("period: 6}", 'period: 6, start: "25:00"}'),
    # building
    "building_not_a_map": BASE[:BASE.index("building:")] + "building: [C1, R1]\n"
                          + BASE[BASE.index("robots:"):],
    "missing_chargers": edit("  chargers: [C1, C2]\n", ""),
    "chargers_not_a_list": edit("[C1, C2]", "C1"),
    "no_charger": edit("[C1, C2]", "[]"),
    "missing_rooms": edit("  rooms:\n    R1: {rate: 1, threshold: 12}\n"
                          "    R2: {rate: 1, threshold: 12, pr: 0.1}\n", ""),
    "rooms_not_a_map": edit("  rooms:\n    R1: {rate: 1, threshold: 12}\n"
                            "    R2: {rate: 1, threshold: 12, pr: 0.1}\n", "  rooms: [R1, R2]\n"),
    "no_room": edit("  rooms:\n    R1: {rate: 1, threshold: 12}\n"
                    "    R2: {rate: 1, threshold: 12, pr: 0.1}\n", "  rooms: {}\n"),
    "room_not_a_map": edit("R1: {rate: 1, threshold: 12}", "R1: 12"),
    "room_without_threshold": edit("R1: {rate: 1, threshold: 12}", "R1: {rate: 1}"),
    "rate_negative": edit("R1: {rate: 1,", "R1: {rate: -1,"),
    "rate_bad_unit": edit("R1: {rate: 1,", "R1: {rate: 1.5/day,"),
    "threshold_zero": edit("R1: {rate: 1, threshold: 12}", "R1: {rate: 1, threshold: 0}"),
    "threshold_too_large": edit("R1: {rate: 1, threshold: 12}",
                                "R1: {rate: 1, threshold: 3000000000}"),
    "pr_not_a_number": edit("pr: 0.1", "pr: high"),
    "pr_outside": edit("pr: 0.1", "pr: 1.5"),
    "pr_sum_above_one": edit("R1: {rate: 1, threshold: 12}",
                             "R1: {rate: 1, threshold: 12, pr: 0.95}"),
    "room_omega_not_integer": edit("R1: {rate: 1, threshold: 12}",
                                   "R1: {rate: 1, threshold: 12, omega: none}"),
    "room_omega_at_threshold": edit("R1: {rate: 1, threshold: 12}",
                                    "R1: {rate: 1, threshold: 12, omega: 12}"),
    "unreachable_room": edit("    - [R1, R2]\n    - [R2, C2]\n", ""),
    # doors
    "doors_not_a_list": edit("  doors:\n    - [C1, R1]\n    - [R1, R2]\n    - [R2, C2]\n",
                             "  doors: {C1: R1, R1: R2, R2: C2}\n"),
    "door_one_end": edit("[R1, R2]", "[R1]"),
    "door_end_not_a_name": edit("[R1, R2]", "[R1, {R2: 1}]"),
    "door_to_nowhere": edit("[R1, R2]", "[R1, R3]"),
    "door_to_itself": edit("[R1, R2]", "[R2, R2]"),
    "duplicate_door": edit("    - [R2, C2]\n", "    - [R2, C2]\n    - [C2, R2]\n"),
    # robots
    "robots_not_a_map": edit(ROBOT, "  - B1\n"),
    "robot_not_a_map": edit(ROBOT, "  B1: C1\n"),
    "robot_without_start": edit("{start: C1, capacity", "{capacity"),
    "start_not_a_name": edit("start: C1,", "start: [C1],"),
    "unknown_charger": edit("start: C1", "start: C3"),
    "start_in_room": edit("start: C1", "start: R1"),
    "two_robots_one_charger": edit(ROBOT, ROBOT + "  B2: {start: C1, capacity: 8, charge: 2}\n"),
    "more_robots_than_chargers": edit(ROBOT, ROBOT + "  B2: {start: C2, capacity: 8, charge: 2}\n"
                                      "  B3: {start: C2, capacity: 8, charge: 2}\n"),
    "robot_without_capacity": edit("capacity: 8, ", ""),
    "capacity_not_integer": edit("capacity: 8", "capacity: big"),
    "charge_not_positive": edit("charge: 2}", "charge: -2}"),
    "capacity_too_large": edit("capacity: 8", "capacity: 5000000000"),
    "robot_omega_above_capacity": edit("charge: 2}", "charge: 2, omega: 9}"),
    # timetable
    "timetable_not_a_map": edit('  R1: ["02:00-03:00"]\n', '  - R1\n'),
    "timetable_unknown_room": edit('  R1: ["02', '  R3: ["02'),
    "timetable_charger": edit('  R1: ["02', '  C1: ["02'),
    "timetable_duplicate_room": edit('  R1: ["02:00-03:00"]\n',
                                     '  R1: ["02:00-03:00"]\n  R1: ["04:00-05:00"]\n'),
    "windows_not_a_list": edit('["02:00-03:00"]', '"02:00-03:00"'),
    "window_malformed": edit('"02:00-03:00"', '"2-3"'),
    "window_empty": edit('"02:00-03:00"', '"03:00-03:00"'),
    "window_outside_period": edit('"02:00-03:00"', '"05:00-07:00"'),
    "window_overlap": edit('"02:00-03:00"', '"02:00-04:00", "03:30-05:00"'),
    # synthesis
    "synthesis_not_a_map": edit("synthesis: {a_lot: 1e7, a_bit: 316, grid: 2}", "synthesis: [1e7]"),
    "a_lot_not_a_number": edit("a_lot: 1e7", "a_lot: lots"),
    "a_lot_not_positive": edit("a_lot: 1e7", "a_lot: 0"),
    "a_bit_negative": edit("a_bit: 316", "a_bit: -1"),
    "grid_out_of_range": edit("grid: 2", "grid: 0"),
    "grid_not_integer": edit("grid: 2", "grid: 2.5"),
}

HEADER = "step,robot,place\n"
GOOD = "".join(f"{t},B1,C1\n" for t in range(7))
schedules = {
    "no_header": GOOD,
    "empty_file": "",
    "wrong_field_count": HEADER + GOOD.replace("3,B1,C1\n", "3,B1\n"),
    "malformed_step": HEADER + GOOD.replace("3,B1,C1\n", "three,B1,C1\n"),
    "step_outside_period": HEADER + GOOD + "7,B1,C1\n",
    "unknown_robot": HEADER + GOOD.replace("3,B1,C1\n", "3,B2,C1\n"),
    "unknown_place": HEADER + GOOD.replace("3,B1,C1\n", "3,B1,R3\n"),
    "duplicate_row": HEADER + GOOD + "3,B1,R1\n",
    "missing_row": HEADER + GOOD.replace("3,B1,C1\n", ""),
}

os.makedirs("cases", exist_ok=True)
with open("cases/base.yml", "w") as f:
    f.write(BASE)
runs = {}
for n, text in scenarios.items():
    name = "scen_" + n + ".yaml"
    with open("cases/" + name, "wb") as f:
        f.write(text.encode())
    runs[name] = "model %s"
for n, text in schedules.items():
    name = "sched_" + n + ".csv"
    with open("cases/" + name, "w") as f:
        f.write(text)
    runs[name] = "verify base.yml --schedule %s"
recur = os.environ.get("RECUR")
for name in sorted(runs):
    first = ""
    if recur:
        cmd = runs[name].replace("%s", name)
        p = subprocess.run(recur + " " + cmd, shell=True, cwd="cases", capture_output=True)
        first = "%d\t%s" % (p.returncode, p.stderr.decode("utf-8", "replace").split("\n")[0])
    print("%s\t%s\t%s" % (name, runs[name], first))
print(len(runs), "cases", file=sys.stderr)
