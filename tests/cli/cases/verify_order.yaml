# A broken schedule for `recur verify`: B1 enters the kitchen while it is in use (step 2),
# then its battery empties in the hall (step 3) and it never gets home (step 6). The
# failures must come in that order, and the table must show B1 frozen from step 3 on.
format: 1
name: verify-order
time: {step: 1h, period: 6, start: "08:00"}
building:
  chargers: [C1]
  rooms:
    Hall: {rate: 1, threshold: 10}
    Kitchen: {rate: 1, threshold: 10}
  doors:
    - [C1, Hall]
    - [Hall, Kitchen]
robots:
  B1: {start: C1, capacity: 3, charge: 2, discharge: 1, omega: 3}
timetable:
  Kitchen: ["10:00-11:00"]
