# args: check die.prism --props die.props --property 2
# exit: 0
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

1 - "one"
Result: 0.8333333333333334
Time: <t> s
--- stderr

