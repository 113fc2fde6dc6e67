# args: replan replan_school.yaml --schedule replan_school.csv --at 12:00 --state replan_state_bad.json
# exit: 2
--- stdout

--- stderr
replan_state_bad.json:3:37: error: the charge of robot "B1" must be a whole number in 0..4 (its capacity)
    "B1": {"place": "C1", "charge": 9},
                                    ^
replan_state_bad.json:4:5: error: unknown robot "B3" (did you mean "B1"?)
    "B3": {"place": "R2", "charge": 2}
    ^
replan_state_bad.json:2:3: error: the state gives no place and charge for robot "B2"
  "robots": {
  ^
replan_state_bad.json:6:37: error: the contamination of room "R3" must be a whole number >= 0
  "rooms": {"R1": 0, "R2": 0, "R3": -1, "R4": 0}
                                    ^
replan_state_bad.json:6:3: error: the state gives no contamination for room "R5"
  "rooms": {"R1": 0, "R2": 0, "R3": -1, "R4": 0}
  ^
