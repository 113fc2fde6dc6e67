# A small outpatient clinic: one corridor joins the robots' two chargers to a waiting room,
# the reception, three exam rooms, a lab and a pharmacy. The corridor is a place the robots
# clean too, rarely; the exam rooms are in use during consultations, the lab in the
# morning, the pharmacy at its opening hours. omega is auto everywhere (the default).
#
# It has no recurrent schedule, and `recur synth examples/clinic.yaml` says why: a robot that
# charges 2 and uses 1 per step can be off its charger at most 16 of the 24 steps (what it uses
# away it must charge back before the day repeats), 32 for both, and keeping every room needs
# at least 33 (docs/large-scale-method.md, "Small awkward buildings"). Faster chargers
# (`charge: 3` for both robots) or a third robot on a third charger give a schedule.
format: 1
name: clinic
time:
  step: 1h
  period: 24
  start: "00:00"
building:
  chargers: [C1, C2]
  rooms:
    Corridor:  {rate: 1, threshold: 24}
    Waiting:   {rate: 1, threshold: 12}
    Reception: {rate: 1, threshold: 12}
    Exam1:     {rate: 1, threshold: 12}
    Exam2:     {rate: 1, threshold: 12}
    Exam3:     {rate: 1, threshold: 12}
    Lab:       {rate: 1, threshold: 10}
    Pharmacy:  {rate: 1, threshold: 16}
  doors:
    - [C1, Corridor]
    - [C2, Corridor]
    - [Corridor, Waiting]
    - [Waiting, Reception]
    - [Corridor, Reception]
    - [Corridor, Exam1]
    - [Corridor, Exam2]
    - [Corridor, Exam3]
    - [Corridor, Lab]
    - [Lab, Pharmacy]
robots:
  B1: {start: C1, capacity: 12, charge: 2, discharge: 1}
  B2: {start: C2, capacity: 12, charge: 2, discharge: 1}
timetable:
  Waiting: ["08:00-12:00", "14:00-18:00"]
  Reception: ["08:00-18:00"]
  Exam1: ["09:00-12:00", "14:00-17:00"]
  Exam2: ["09:00-12:00", "14:00-17:00"]
  Exam3: ["10:00-12:00", "15:00-18:00"]
  Lab: ["07:00-11:00"]
  Pharmacy: ["09:00-13:00", "15:00-19:00"]
