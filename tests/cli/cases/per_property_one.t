# args: check grow.prism --props mixed.props --const N=2,fast=false --property 4
# exit: 0
--- stdout
Model: grow.prism (dtmc)
States: 3 (1 initial)
Transitions: 5
Build time: <t> s

P=? [ F[2,1] x=N ]  [N=2,fast=false]
Result: 0
Time: <t> s
--- stderr

