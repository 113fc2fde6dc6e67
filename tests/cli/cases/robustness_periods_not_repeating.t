# args: robustness robustness_school.yaml --schedule robustness_school_open.csv --periods 2
# exit: 2
--- stdout

--- stderr
error: robot B2 does not end where it starts, so the schedule does not repeat: --periods must be 1
