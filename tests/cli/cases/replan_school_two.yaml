# The paper's school building with two robots and halved batteries (Section 4.1, Figure 4b
# and c), with the parameters of ../shared/case-study/two_robots_frtrans.prism, including
# its omega charge threshold 4 (chgthres, full batteries). With omega on auto the least
# energy is the same (36), but the exact method then also chooses both start charges,
# which makes its search a hundred times larger.
format: 1
name: school-two-robots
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
  B1: {start: C1, capacity: 4, charge: 3, discharge: 1, omega: 4}
  B2: {start: C2, capacity: 4, charge: 3, discharge: 1, omega: 4}
timetable:
  R1: ["08:00-10:00"]
  R2: ["12:00-14:00"]
  R3: ["10:00-12:00"]
  R4: ["15:00-16:00"]
synthesis:
  a_lot: 1e7
  a_bit: 316
  grid: 1
