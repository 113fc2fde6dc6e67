# args: check die.prism --props die_k.props
# exit: 2
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

P=? [ F s=7 & d=K ]
Error: die_k.props:2:17: error: constant 'K' is undefined (give its value with --const K=...)
--- stderr
die_k.props:2:17: error: constant 'K' is undefined (give its value with --const K=...)
P=? [ F s=7 & d=K ]
                ^
