# args: verify verify_order.yaml --schedule verify_fallback.csv
# exit: 1
--- stdout
t  | 0  1    2  3    4  5  6
B1 | C1 Hall C1 Hall C1 C1 C1
omegaC fails for Kitchen at step 6: Kitchen ends with contamination 6, above its omega 0 (omega fell back to 0, a clean room: from every contamination that repeats each period, the room reaches its threshold)
omega: B1=3 Hall=3 Kitchen=0
energy: 2
model checker: agrees with the simulator on every requirement
verdict: not recurrent: safe for one period only, the schedule cannot repeat (JSON verdict "correct")
--- stderr

