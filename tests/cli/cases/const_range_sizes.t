# args: check grow.prism --prop "P=? [ F<=2 x=N ]" --const N=1:1:3,fast=true
# exit: 0
--- stdout
Constants: N=1,fast=true
Model: grow.prism (dtmc)
States: 2 (1 initial)
Transitions: 3
Build time: <t> s

P=? [ F<=2 x=N ]  [N=1,fast=true]
Result: 0.99
Time: <t> s

Constants: N=2,fast=true
Model: grow.prism (dtmc)
States: 3 (1 initial)
Transitions: 5
Build time: <t> s

P=? [ F<=2 x=N ]  [N=2,fast=true]
Result: 0.81
Time: <t> s

Constants: N=3,fast=true
Model: grow.prism (dtmc)
States: 4 (1 initial)
Transitions: 7
Build time: <t> s

P=? [ F<=2 x=N ]  [N=3,fast=true]
Result: 0
Time: <t> s
--- stderr

