# The paper's school building (Figure 1, Section 4.1) with one robot: five rooms, two
# chargers, the room-use timetable of Figure 1b. Contamination grows by 1 per hour; R5's
# threshold is twice the others'.
format: 1
name: school-one-robot
time:
  step: 1h
  period: 24
  start: "00:00"
building:
  chargers: [C1, C2]
  rooms:
    R1: {rate: 1, threshold: 12}
    R2: {rate: 1, threshold: 12}
    R3: {rate: 1, threshold: 12}
    R4: {rate: 1, threshold: 12}
    R5: {rate: 1, threshold: 24}
  doors:
    - [C1, R1]
    - [R1, R2]
    - [R1, R3]
    - [R1, R4]
    - [R1, C2]
    - [C2, R5]
    - [R5, R4]
robots:
  B1: {start: C1, capacity: 8, charge: 2, discharge: 1}
timetable:
  R1: ["08:00-10:00"]
  R2: ["12:00-14:00"]
  R3: ["10:00-12:00"]
  R4: ["15:00-16:00"]
synthesis:
  a_lot: 1e7
  a_bit: 316
  grid: 2
