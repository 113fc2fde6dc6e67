# args: replan replan_school_two.yaml --schedule replan_school_two.csv --at 10:00 --down B2
# exit: 1
--- stdout
Replanning school-two-robots from step 10 (10:00) to step 24; B2 down in R4 (out of service, blocking its place)
rejoins the recurrent schedule of the robots in service (B1) at step 24: B1 on C1 with charge >= 4, R1 <= 1, R2 <= 6, R3 <= 10, R4 <= 2, R5 <= 3
cannot keep every requirement: no schedule from step 10 (10:00) keeps every room and rejoins the recurrent schedule of the robots in service (B1) (the search was complete)
  R4: CT from step 22 (22:00): R4 reaches its threshold 12 at step 22 (22:00) (it cannot be kept even alone); B2 is down in it, so nobody can clean it
  R5: omegaC from step 24 (00:00): R5 ends the period with contamination 15, above the 3 the next period starts from (on the least-energy schedule that keeps the other rooms)
verdict: cannot-keep
--- stderr

