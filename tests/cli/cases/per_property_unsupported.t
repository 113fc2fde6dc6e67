# args: check grow.prism --prop "filter(print, P=? [ F x=N ])" --prop "P=? [ F<=2 x=N ]" --const N=2,fast=true
# exit: 3
--- stdout
Model: grow.prism (dtmc)
States: 3 (1 initial)
Transitions: 5
Build time: <t> s

filter(print, P=? [ F x=N ])  [N=2,fast=true]
Error: unsupported: filter(print, ...)

P=? [ F<=2 x=N ]  [N=2,fast=true]
Result: 0.81
Time: <t> s
--- stderr
unsupported: filter(print, ...)
