# args: replan replan_school.yaml --schedule replan_school.csv --at 10:30
# exit: 2
--- stdout

--- stderr
error: --at 10:30 is not a step of the period (steps of 60 min from 00:00, 24 of them); the nearest are 10:00 (step:10) and 11:00 (step:11)
