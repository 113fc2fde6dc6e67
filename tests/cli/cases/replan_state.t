# args: replan replan_school.yaml --schedule replan_school.csv --at 12:00 --state replan_state_clean.json
# exit: 0
--- stdout
Replanning replan-school from step 12 (12:00) to step 24
rejoins the schedule (--schedule) at step 24: B1 on C1 with charge >= 4, B2 on C2 with charge >= 4, R1 <= 1, R2 <= 9, R3 <= 6, R4 <= 2, R5 <= 3
t  | 12 13 14 15 16 17 18 19 20 21 22 23 24
B1 | C1 C1 C1 C1 C1 C1 C1 C1 C1 R1 R2 R1 C1
B2 | C2 C2 C2 C2 C2 R1 R3 R1 C2 R5 R4 R5 C2
every requirement holds from step 12 (MOVE, BC, CT, UT) and the end state rejoins the cycle (FR, omegaR, omegaC)
energy: 20 (steps 12..23, robots in service)
optimal: the search was complete, so no such schedule uses less energy
model checker: agrees with the simulator (M^sigma of the rest of the period, 13 states)
verdict: replanned
--- stderr

