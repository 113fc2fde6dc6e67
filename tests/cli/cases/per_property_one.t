# args: check grow.prism --props mixed.props --const N=2,fast=false --property 4
# exit: 2
--- stdout
Model: grow.prism (dtmc)
States: 3 (1 initial)
Transitions: 5
Build time: <t> s

P=? [ F[2,1] x=N ]  [N=2,fast=false]
Error: mixed.props:5:7: error: empty time bound [2,1]: no step lies in it
--- stderr
mixed.props:5:7: error: empty time bound [2,1]: no step lies in it
P=? [ F[2,1] x=N ]
      ^~~~~~~~~~
