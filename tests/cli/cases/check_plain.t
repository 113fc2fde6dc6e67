# args: check die.prism --props die.props
# exit: 0
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

"one": P=? [ F s=7 & d=k ]
Result: 0.16666666666666666 (+/- 2.45e-13)
Time: <t> s

1 - "one"
Result: 0.8333333333333334
Time: <t> s

P>=1 [ F "done" ]
Result: true
Time: <t> s

R{"coin_flips"}=? [ F "done" ]
Result: 3.6666666666666665 (+/- 3.79e-12)
Time: <t> s
--- stderr

