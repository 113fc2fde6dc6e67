# args: check die.prism --props die.props --timeout 0
# exit: 2
--- stdout

--- stderr
recur: error: --timeout: must be positive, not 0 (leave --timeout out for no limit)
