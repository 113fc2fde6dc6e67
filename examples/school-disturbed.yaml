# The school with two robots (school-two-robots.yaml) with full batteries (capacity 8, omega
# 8), and a disturbed day: the benchmark scenario of `recur robustness` and
# `recur synth --margin` (docs/robustness.md, bench/robustness.py). The planners ignore the
# disturbances section; recur robustness reads it. The disturbance set:
# - R1-R4 gain one extra unit of contamination with probability 0.1 at each step without a
#   robot, R2 two extra units with probability 0.3 at each step while it is in use;
# - the use of R2 (12:00-14:00) ends one hour late with probability 0.2;
# - B1 breaks down with probability 0.01 per step and stays down for 3 steps.
format: 1
name: school-disturbed
time:
  step: 1h
  period: 24
  start: "00:00"
building:
  chargers: [C1, C2]
  rooms:
    R1: {rate: 1, threshold: 12, pr: 0.08}
    R2: {rate: 1, threshold: 12, pr: 0.08}
    R3: {rate: 1, threshold: 12, pr: 0.08}
    R4: {rate: 1, threshold: 12, pr: 0.08}
    R5: {rate: 1, threshold: 24, pr: 0.04}
  doors:
    - [C1, R1]
    - [R1, R2]
    - [R1, R3]
    - [R1, R4]
    - [R1, C2]
    - [C2, R5]
    - [R5, R4]
robots:
  B1: {start: C1, capacity: 8, charge: 3, discharge: 1, omega: 8}
  B2: {start: C2, capacity: 8, charge: 3, discharge: 1, omega: 8}
timetable:
  R1: ["08:00-10:00"]
  R2: ["12:00-14:00"]
  R3: ["10:00-12:00"]
  R4: ["15:00-16:00"]
synthesis:
  a_lot: 1e7
  a_bit: 316
  grid: 1
disturbances:
  rooms:
    R1: {extra: {0: 0.9, 1: 0.1}}
    R2: {extra: {0: 0.7, 2: 0.3}, when: in-use, overrun: {0: 0.8, 1: 0.2}}
    R3: {extra: {0: 0.9, 1: 0.1}}
    R4: {extra: {0: 0.9, 1: 0.1}}
  robots:
    B1: {fail: 0.01, down: 3}
