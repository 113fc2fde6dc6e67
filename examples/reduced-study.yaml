# The building of the paper's parameter study (RQ2, Section 4.2, its figure "runs"): the
# reduced building of examples/reduced.yaml (R1..R4 around R1, charger C1, one robot) with
# the case study's charge rate 3 (../shared/case-study/reduced_cr3_frtrans.prism) and room
# thresholds of 15 instead of 12. `recur sweep examples/reduced-study.yaml` runs the paper's
# 320 points; docs/sweep.md shows the figure and explains the thresholds.
#
# Why 15: the paper does not publish the parameters of this model (its 4,879 states and
# 35,014 transitions match no setting of the listings). With threshold 12 and T = 24, a room
# visited at steps s_1 < ... < s_n is recurrent only when s_n - s_1 >= T - threshold = 12
# (started at its omega it must not reach 12 before s_1, and it must be back at omega by T).
# The POMDP has no reason to clean late in the period (its flags start false and nothing is
# penalised after T), so its strategies visit each room about every 11 steps and are never
# recurrent: the study then shows two regions (docs/sweep.md). From threshold 15 on, the
# three regions of the paper appear. The exact method finds the optimum here: energy 41.
format: 1
name: reduced-study
time:
  step: 1h
  period: 24
  start: "00:00"
building:
  chargers: [C1]
  rooms:
    R1: {rate: 1, threshold: 15, pr: 0.1}
    R2: {rate: 1, threshold: 15, pr: 0.1}
    R3: {rate: 1, threshold: 15, pr: 0.1}
    R4: {rate: 1, threshold: 15, pr: 0.1}
  doors:
    - [C1, R1]
    - [R1, R2]
    - [R1, R3]
    - [R1, R4]
robots:
  B1: {start: C1, capacity: 6, charge: 3, discharge: 1, omega: 6}
timetable:
  R1: ["08:00-10:00"]
  R2: ["12:00-14:00"]
  R3: ["10:00-12:00"]
  R4: ["15:00-16:00"]
synthesis:
  a_lot: 1e7
  a_bit: 316
  grid: 2
