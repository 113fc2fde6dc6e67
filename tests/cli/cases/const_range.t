# args: check die.prism --props die_k.props --const K=1:3
# exit: 0
--- stdout
Constants: K=1
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

P=? [ F s=7 & d=K ]  [K=1]
Result: 0.16666666666666666 (+/- 2.45e-13)
Time: <t> s

Constants: K=2
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

P=? [ F s=7 & d=K ]  [K=2]
Result: 0.16666666666666666 (+/- 2.45e-13)
Time: <t> s

Constants: K=3
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

P=? [ F s=7 & d=K ]  [K=3]
Result: 0.16666666666666666 (+/- 2.45e-13)
Time: <t> s
--- stderr

