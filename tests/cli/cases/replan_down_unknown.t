# args: replan replan_school.yaml --schedule replan_school.csv --at 10:00 --down B3
# exit: 2
--- stdout

--- stderr
error: --down B3: no such robot (did you mean "B1"?)
