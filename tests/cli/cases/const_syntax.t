# args: check die.prism --prop 'P=? [ F "done" ]' --const K
# exit: 2
--- stdout

--- stderr
error: --const: expected name=value, found "K"
