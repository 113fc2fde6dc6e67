# The reduced building of the paper's RQ2 (Section 4.2): rooms R1..R4 around R1, one charger
# C1, one robot. The parameters are those of ../shared/case-study/reduced_cr3_frtrans.prism
# except the charge rate. Why rate 4: at rate 2 no schedule at all keeps every room below
# its threshold, and at rate 3 (the case study's) a correct schedule exists but no
# recurrent one, with robot omega 6 or auto: `recur synth --method exact` shows both by a
# complete search (docs/exact-method.md). Rate 4 is the least rate with a recurrent
# schedule (optimal energy 53).
format: 1
name: reduced
time:
  step: 1h
  period: 24
  start: "00:00"
building:
  chargers: [C1]
  rooms:
    R1: {rate: 1, threshold: 12, pr: 0.1}
    R2: {rate: 1, threshold: 12, pr: 0.1}
    R3: {rate: 1, threshold: 12, pr: 0.1}
    R4: {rate: 1, threshold: 12, pr: 0.1}
  doors:
    - [C1, R1]
    - [R1, R2]
    - [R1, R3]
    - [R1, R4]
robots:
  B1: {start: C1, capacity: 6, charge: 4, discharge: 1, omega: 6}
timetable:
  R1: ["08:00-10:00"]
  R2: ["12:00-14:00"]
  R3: ["10:00-12:00"]
  R4: ["15:00-16:00"]
synthesis:
  a_lot: 1e7
  a_bit: 316
  grid: 2
