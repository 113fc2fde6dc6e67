format: 1
name: bad-input base
time: {step: 1h, period: 6}
building: [C1, R1]
robots:
  B1: {start: C1, capacity: 8, charge: 2}
timetable:
  R1: ["02:00-03:00"]
synthesis: {a_lot: 1e7, a_bit: 316, grid: 2}
