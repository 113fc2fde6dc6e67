# args: verify verify_order.yaml --schedule verify_order.csv
# exit: 1
--- stdout
t  | 0  1    2       3    4      5      6
B1 | C1 Hall Kitchen Hall (Hall) (Hall) (Hall)
stopped at step 3 (11:00): B1's battery is empty in Hall; no robot moves after it (the places in brackets are where they stay)
UT fails for Kitchen at step 2: B1 is in Kitchen while it is in use (10:00)
BC fails for B1 at step 3: B1's battery is empty in Hall
FR fails for B1 at step 6: B1 ends in Hall, not on C1
omegaR fails for B1 at step 6: B1 ends with charge 0, below its omega 3
omega: B1=3 Hall=1 Kitchen=2
energy: 12
model checker: agrees with the simulator on every requirement
verdict: unsafe: a safety requirement fails (JSON verdict "incorrect")
--- stderr

