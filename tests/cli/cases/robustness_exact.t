# args: robustness robustness_school.yaml --schedule robustness_school.csv --method exact --periods 2
# exit: 0
--- stdout
Robustness of the schedule of school-two-robots under the scenario's disturbances
Method: exact (the induced Markov chain, at most 1579 states per step; bounds from rounding down and up)

Probability of a violation
requirement subject     within 1 period                         within 2 periods
MOVE        B1          0.114013616 (+/- 8.6e-16)               0.215094173 (+/- 7.2e-15)
MOVE        B2          0.114013616 (+/- 8.6e-16)               0.215094173 (+/- 7.2e-15)
FR          B1          0.000591118 (+/- 2.5e-18)               0.001180092 (+/- 2.0e-17)
FR          B2          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
omegaR      B1          0.000591118 (+/- 2.5e-18)               0.001180092 (+/- 2.0e-17)
omegaR      B2          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
omegaC      R1          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
omegaC      R2          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
omegaC      R3          0.000149142 (+/- 5.7e-19)               0.000298084 (+/- 2.9e-18)
omegaC      R4          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
omegaC      R5          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
BC          B1          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
BC          B2          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
CT          R1          0.000053657 (+/- 5.4e-20)               0.000106915 (+/- 9.4e-19)
CT          R2          0.114157619 (+/- 8.3e-17)               0.213449744 (+/- 1.4e-15)
CT          R3          0.115626409 (+/- 4.6e-16)               0.217766906 (+/- 2.2e-15)
CT          R4          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
CT          R5          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
UT          R1          0.127331538 (+/- 1.1e-16)               0.236785036 (+/- 2.8e-15)
UT          R2          0.004369528 (+/- 4.3e-18)               0.008641477 (+/- 6.1e-17)
UT          R3          0.000000000 (+/- 0.0e+00)               0.000000242 (+/- 1.2e-21)
UT          R4          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
UT          R5          0.000000000 (+/- 0.0e+00)               0.000000000 (+/- 0.0e+00)
safety      all         0.260501785 (+/- 5.6e-16)               0.451866255 (+/- 2.5e-15)
any         all         0.260507945 (+/- 5.6e-16)               0.451870821 (+/- 2.5e-15)

Rooms (contamination counted up to the threshold)
room        threshold nominal worst slack  expected worst (1 period; 2 periods)
R1          12        5             6      5.186081016 (+/- 4.3e-14); 5.485488356 (+/- 3.3e-13)
R2          12        11            0      11.114157619 (+/- 7.5e-14); 11.213449744 (+/- 1.3e-13)
R3          12        11            0      11.115626409 (+/- 4.8e-14); 11.217766906 (+/- 1.0e-13)
R4          12        11            0      11.000000000 (+/- 1.1e-13); 11.000000000 (+/- 1.1e-13)
R5          24        11            12     11.000000000 (+/- 7.5e-14); 11.000000000 (+/- 1.2e-13)

Rooms' slack under the disturbances (steps before the threshold at the tightest point of a day; -1: reached)
room        expected (1 period)                     least (probability > 0) expected (2 periods)                    least (probability > 0)
R1          5.813918984 (+/- 5.2e-14)               -1                      5.514511644 (+/- 3.4e-13)               -1
R2          -0.114157619 (+/- 5.2e-15)              -1                      -0.213449744 (+/- 8.7e-15)              -1
R3          -0.115626409 (+/- 3.6e-15)              -1                      -0.217766906 (+/- 6.5e-15)              -1
R4          0.000000000 (+/- 7.5e-15)               0                       0.000000000 (+/- 1.0e-14)               0
R5          12.000000000 (+/- 8.2e-14)              12                      12.000000000 (+/- 1.4e-13)              12

Robots
robot       capacity  nominal least charge  slack
B1          4         1                     0
B2          4         1                     0

slack: steps the room could go uncleaned (the battery could go uncharged) at its tightest point on the nominal day
--- stderr

