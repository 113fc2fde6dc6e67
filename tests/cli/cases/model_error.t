# args: check bad.prism --prop 'P=? [ F x=2 ]'
# exit: 2
--- stdout

--- stderr
bad.prism:5:17: error: unknown identifier 'y' (did you mean "x"?)
  [] x=2 -> (x'=y);
                ^
