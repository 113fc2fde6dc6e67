# args: check die.prism --props die.props --max-states -1
# exit: 2
--- stdout

--- stderr
recur: error: --max-states: not a whole number of states: "-1"
