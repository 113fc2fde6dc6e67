# args: check die.prism --props die_k.props --const K=x
# exit: 2
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s
--- stderr
die_k.props:1:1: error: --const K=x: not a valid int value
const int K;
^~~~~~~~~~~~
