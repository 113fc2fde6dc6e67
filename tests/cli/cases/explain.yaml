format: 1
time:
  step: 1h
  period: 12
building:
  chargers: [C1]
  rooms:
    R1: {threshold: 6}
    R2: {rate: 2, threshold: 9, pr: 0.1, omega: 3}
  doors:
    - [C1, R1]
    - [R1, R2]
robots:
  B1: {start: C1, capacity: 6, charge: 2}
timetable:
  R2: ["03:30-05:00"]
