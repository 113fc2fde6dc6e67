# args: check die.prism --props die_k.props --const K=5:4
# exit: 2
--- stdout

--- stderr
error: --const K=5:4: the range is empty (low:high needs low <= high)
