# args: check die.prism --props die.props --timeout nan
# exit: 2
--- stdout

--- stderr
recur: error: --timeout: not a number of seconds: "nan"
