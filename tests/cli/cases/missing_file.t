# args: check nothere.prism --prop 'P=? [ F true ]'
# exit: 2
--- stdout

--- stderr
nothere.prism: error: cannot open file: No such file or directory
