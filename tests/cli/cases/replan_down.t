# args: replan replan_school.yaml --schedule replan_school.csv --at 14:00 --state replan_state_clean.json --down B2
# exit: 0
--- stdout
Replanning replan-school from step 14 (14:00) to step 24; B2 down in C2 (out of service, blocking its place)
rejoins the recurrent schedule of the robots in service (B1) at step 24: B1 on C1 with charge >= 4, R1 <= 1, R2 <= 6, R3 <= 10, R4 <= 2, R5 <= 3
t  | 14 15 16 17 18 19 20 21 22 23 24
B1 | C1 C1 C1 R1 R2 R1 C1 R5 R4 R1 C1
B2 | C2 C2 C2 C2 C2 C2 C2 C2 C2 C2 C2  (down)
every requirement holds from step 14 (MOVE, BC, CT, UT) and the end state rejoins the cycle (FR, omegaR, omegaC)
energy: 12 (steps 14..23, robots in service)
optimal: the search was complete, so no such schedule uses less energy
model checker: agrees with the simulator (M^sigma of the rest of the period, 11 states)
next periods: the recurrent schedule of the robots in service (B1), energy 36, recurrent
t  | 0  1  2  3  4  5  6  7  8  9  10 11 12 13 14 15 16 17 18 19 20 21 22 23 24
B1 | C1 R1 R3 R1 C1 R1 R2 R1 C1 R5 R4 R5 C1 R1 R3 R1 C1 R1 R2 R1 C1 R5 R4 R1 C1
verdict: replanned
--- stderr

