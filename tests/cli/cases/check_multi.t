# args: check multi.prism --props multi.props
# exit: 0
--- stdout
Model: multi.prism (mdp)
States: 4 (1 initial)
Transitions: 6
Choices: 5
Build time: <t> s

multi(P>=0.3 [ F "A" ], P>=0.7 [ F "B" ])
Result: true
Time: <t> s

multi(P>=0.3 [ F "A" ], P>=0.75 [ F "B" ])
Result: false
Time: <t> s

multi(R{"ra"}max=? [ C ], P>=0.7 [ F "B" ])
Result: 0.5 (+/- 0)
Time: <t> s

multi(Pmax=? [ F "A" ], Pmax=? [ F "B" ])
Result: Pareto curve, 2 points: (0, 1) (0.6, 0.4) (no guaranteed error bound)
Time: <t> s
--- stderr

