# replan tests: the school of school-two-robots.yaml with one more door (C1-R5), so that one
# robot can keep the building alone when the other is down on C2.
format: 1
name: replan-school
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
    - [C1, R5]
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
