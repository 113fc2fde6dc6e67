# args: check grow.prism --prop "P=? [ F<=2 x=N ]" --prop "E [ F<=2 x=N ]" --prop "P=? [ F x=N ]" --const N=2,fast=true
# exit: 3
--- stdout
Model: grow.prism (dtmc)
States: 3 (1 initial)
Transitions: 5
Build time: <t> s

P=? [ F<=2 x=N ]  [N=2,fast=true]
Result: 0.81
Time: <t> s

E [ F<=2 x=N ]  [N=2,fast=true]
Error: unsupported: time-bounded CTL operators

P=? [ F x=N ]  [N=2,fast=true]
Result: 1 (+/- 0)
Time: <t> s
--- stderr
unsupported: time-bounded CTL operators
