# args: check die.prism --props die.props --property 1 --timeout 9.3e18
# exit: 0
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

"one": P=? [ F s=7 & d=k ]
Result: 0.16666666666666666 (+/- 2.45e-13)
Time: <t> s
--- stderr

