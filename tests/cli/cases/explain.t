# args: synth explain.yaml --explain
# exit: 0
--- stdout
Values of explain.yaml as recur resolves them (format: docs/scenario-format.md):
  name = "explain"                                               the file's name
  time.step = 1h                                                 explain.yaml:3
  time.period = 12 steps (12h)                                   explain.yaml:4
  time.start = "00:00"                                           default: clock time of step 0
  building.rooms.R1.rate = 1 per step                            default: contamination added per step without a robot
  building.rooms.R1.threshold = 6                                explain.yaml:8
  building.rooms.R1.pr = 0.16666666666666666 (= rate/threshold)  default: probability per step that the room's contamination flag is set in M
  building.rooms.R1.omega = auto                                 default: the tightest contamination the schedule repeats from (least fixed point of the period map)
  building.rooms.R2.rate = 2 per step                            explain.yaml:9
  building.rooms.R2.threshold = 9                                explain.yaml:9
  building.rooms.R2.pr = 0.1                                     explain.yaml:9
  building.rooms.R2.omega = 3                                    explain.yaml:9
  timetable.R2 = 03:30-05:00 -> in use at steps 3..4             explain.yaml:16
  robots.B1.start = C1                                           explain.yaml:14
  robots.B1.capacity = 6                                         explain.yaml:14
  robots.B1.charge = 2 per step                                  explain.yaml:14
  robots.B1.discharge = 1 per step                               default: charge lost per step that ends in a room
  robots.B1.omega = auto                                         default: the tightest charge the schedule repeats from (greatest fixed point of the period map); in M the robot starts full and must end full
  building.doors = 2 doors                                       explain.yaml:11
  synthesis.a_lot = 10000000                                     default: penalty for an empty battery, for not being home with enough charge at T, and for entering a room in use
  synthesis.a_bit = 316                                          default: penalty per step for each set contamination flag
  synthesis.grid = 2                                             default: fixed-grid resolution g of the POMDP synthesis
--- stderr
explain.yaml:16:8: warning: window "03:30-05:00" is not on the grid of 60 min steps from 00:00: it blocks every step it overlaps, 03:00-05:00
  R2: ["03:30-05:00"]
       ^
