# args: check rate.prism --prop 'P=? [ F x ]'
# exit: 3
--- stdout

--- stderr
unsupported: model type ctmc (recur handles dtmc, mdp and pomdp)
