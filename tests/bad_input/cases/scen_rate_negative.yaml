format: 1
name: bad-input base
time: {step: 1h, period: 6}
building:
  chargers: [C1, C2]
  rooms:
    R1: {rate: -1, threshold: 12}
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
