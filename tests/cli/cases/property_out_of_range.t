# args: check die.prism --props die.props --property 9
# exit: 2
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s
--- stderr
error: --property 9: die.props has 4 properties
