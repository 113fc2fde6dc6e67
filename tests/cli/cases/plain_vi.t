# args: check die.prism --prop 'P=? [ F s=7 & d=6 ]' --plain-vi
# exit: 0
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

P=? [ F s=7 & d=6 ]
Result: 0.16666650772094727 (no guaranteed error bound)
Time: <t> s
--- stderr

