# args: robustness robustness_school.yaml
# exit: 2
--- stdout

--- stderr
error: recur robustness needs --schedule FILE
