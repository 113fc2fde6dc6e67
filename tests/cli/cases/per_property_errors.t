# args: check grow.prism --props mixed.props --const N=2,fast=false
# exit: 3
--- stdout
Model: grow.prism (dtmc)
States: 3 (1 initial)
Transitions: 5
Build time: <t> s

P=? [ F<=2 x=N ]  [N=2,fast=false]
Result: 0.25
Time: <t> s

P=? [ X<=2 x=1 ]  [N=2,fast=false]
Error: unsupported: time-bounded X

P=? [ F x=N ]  [N=2,fast=false]
Result: 1 (+/- 0)
Time: <t> s

P=? [ F[2,1] x=N ]  [N=2,fast=false]
Result: 0
Time: <t> s

P=? [ x=0 U<=3 x=N ]  [N=2,fast=false]
Result: 0
Time: <t> s
--- stderr
unsupported: time-bounded X
