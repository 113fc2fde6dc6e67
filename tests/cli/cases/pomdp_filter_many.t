# args: check pomdp_filter.prism --prop 'filter(max, Pmax=? [ F t=1 ], t=0)'
# exit: 3
--- stdout
Model: pomdp_filter.prism (pomdp)
States: 4 (1 initial)
Transitions: 6
Choices: 4
Observations: 2
Build time: <t> s

filter(max, Pmax=? [ F t=1 ], t=0)
Error: unsupported: filter(max, ...) over 3 states of a POMDP (POMDPs are solved from a single start state, as in PRISM)
--- stderr
unsupported: filter(max, ...) over 3 states of a POMDP (POMDPs are solved from a single start state, as in PRISM)
