# args: check grow.prism --props mixed.props --const N=2,fast=false
# exit: 2
--- stdout
Model: grow.prism (dtmc)
States: 3 (1 initial)
Transitions: 5
Build time: <t> s

P=? [ F<=2 x=N ]  [N=2,fast=false]
Result: 0.25
Time: <t> s

P=? [ X<=2 x=1 ]  [N=2,fast=false]
Error: mixed.props:3:7: error: bounds cannot be attached to the X operator (PRISM refuses them too)

P=? [ F x=N ]  [N=2,fast=false]
Result: 1 (+/- 0)
Time: <t> s

P=? [ F[2,1] x=N ]  [N=2,fast=false]
Error: mixed.props:5:7: error: empty time bound [2,1]: no step lies in it

P=? [ x=0 U<=3 x=N ]  [N=2,fast=false]
Result: 0
Time: <t> s
--- stderr
mixed.props:3:7: error: bounds cannot be attached to the X operator (PRISM refuses them too)
P=? [ X<=2 x=1 ]
      ^~~~~~~~
mixed.props:5:7: error: empty time bound [2,1]: no step lies in it
P=? [ F[2,1] x=N ]
      ^~~~~~~~~~
