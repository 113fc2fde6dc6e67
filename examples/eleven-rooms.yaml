# The paper's scaling case (Section 5): three robots, eleven rooms, T = 12, capacity 6. The
# paper gives no layout; this is the building of ../shared/case-study/scaled_3r11.prism.
# Robot omega 6 (full batteries at the end of the period, as in scaled_3r11.prism): with
# omega on auto the exact method must also choose every robot's start charge, which
# multiplies its search by up to 6^3 and leaves the search incomplete after 20 s; at
# omega 6 the complete search shows energy 78 optimal in seconds.
format: 1
name: eleven-rooms
time:
  step: 1h
  period: 12
  start: "00:00"
building:
  chargers: [C1, C2, C3]
  rooms:
    R1: {rate: 1, threshold: 12, pr: 0.036}
    R2: {rate: 1, threshold: 12, pr: 0.036}
    R3: {rate: 1, threshold: 12, pr: 0.036}
    R4: {rate: 1, threshold: 12, pr: 0.036}
    R5: {rate: 1, threshold: 12, pr: 0.036}
    R6: {rate: 1, threshold: 12, pr: 0.036}
    R7: {rate: 1, threshold: 12, pr: 0.036}
    R8: {rate: 1, threshold: 12, pr: 0.036}
    R9: {rate: 1, threshold: 12, pr: 0.036}
    R10: {rate: 1, threshold: 12, pr: 0.036}
    R11: {rate: 1, threshold: 12, pr: 0.036}
  doors:
    - [C1, R1]
    - [R1, R2]
    - [R1, R3]
    - [R1, R4]
    - [R1, R5]
    - [R5, R6]
    - [R5, R7]
    - [R5, C2]
    - [R5, R9]
    - [R9, R8]
    - [R9, R10]
    - [R9, R11]
    - [R9, C3]
    - [R4, R6]
    - [R8, R7]
robots:
  B1: {start: C1, capacity: 6, charge: 2, discharge: 1, omega: 6}
  B2: {start: C2, capacity: 6, charge: 2, discharge: 1, omega: 6}
  B3: {start: C3, capacity: 6, charge: 2, discharge: 1, omega: 6}
timetable:
  R1: ["02:00-04:00"]
  R2: ["04:00-06:00"]
  R3: ["03:00-05:00"]
  R4: ["06:00-07:00"]
  R6: ["08:00-10:00"]
  R10: ["05:00-07:00"]
synthesis:
  a_lot: 1e7
  a_bit: 316
  grid: 1
