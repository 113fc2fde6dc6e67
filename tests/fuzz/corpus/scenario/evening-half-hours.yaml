format: 1
name: evening
time: {step: 30m, period: 8, start: "22:00"}
building:
  chargers: [C1]
  rooms:
    R1: {rate: 2, threshold: 9, pr: 0.2, omega: 3}
    R2: {threshold: 5}
  doors: [[C1, R1], [R1, R2]]
robots:
  B1: {start: C1, capacity: 6, charge: 3, discharge: 2, omega: auto}
timetable:
  R1: ["23:30-00:30", "01:00-01:15"]
  R2: []
synthesis: {a_lot: 1000.5, a_bit: 0, grid: 3}
