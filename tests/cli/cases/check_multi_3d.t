# args: check multi.prism --prop 'multi(Pmax=? [ F "A" ], Pmax=? [ F "B" ], Pmax=? [ G !"A" ])'
# exit: 3
--- stdout
Model: multi.prism (mdp)
States: 4 (1 initial)
Transitions: 6
Choices: 5
Build time: <t> s

multi(Pmax=? [ F "A" ], Pmax=? [ F "B" ], Pmax=? [ G !"A" ])
Error: unsupported: multi(...) with more than two =? objectives (Pareto sets in 3 or more dimensions)
--- stderr
unsupported: multi(...) with more than two =? objectives (Pareto sets in 3 or more dimensions)
