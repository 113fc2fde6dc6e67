# args: check die.prism --prps die.props
# exit: 2
--- stdout

--- stderr
recur: error: The following arguments were not expected: die.props --prps (did you mean "--props"?)
