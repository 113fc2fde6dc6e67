# args: check die.prism --props die.props --memory-limit nan
# exit: 2
--- stdout

--- stderr
error: --memory-limit must be a positive size, not "nan"
