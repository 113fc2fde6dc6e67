# args: check die.prism --props die_k.props --const K=1:3:0
# exit: 2
--- stdout

--- stderr
error: --const K=1:3:0: the range is empty (low:step:high needs low <= high)
