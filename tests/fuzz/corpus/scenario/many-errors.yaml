format: 2
nmae: x
time: {step: 1x, period: 1, start: "25:00"}
building:
  chargers: [C1, C1]
  rooms:
    R1: {rate: -1, threshold: 0, pr: 1.5, omega: big, colour: red}
    R2: [1]
  doors: [[C1, R9], [C1], [R1, R1]]
robots:
  B1: {start: R1, capacity: 0, charge: x}
timetable:
  R1: ["8-10", "10:00-10:00"]
synthesis: {a_lot: -1, a_bit: -2, grid: 0}
