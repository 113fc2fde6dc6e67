# args: replan replan_school.yaml --schedule replan_school.csv --at step:12 --state replan_state_dirty.json
# exit: 1
--- stdout
Replanning replan-school from step 12 (12:00) to step 24
rejoins the schedule (--schedule) at step 24: B1 on C1 with charge >= 4, B2 on C2 with charge >= 4, R1 <= 1, R2 <= 9, R3 <= 6, R4 <= 2, R5 <= 3
cannot keep every requirement: the state at step 12 (12:00) already breaks a requirement
  R2: CT from step 12 (12:00): R2 is at its threshold 12 already
verdict: cannot-keep
--- stderr

