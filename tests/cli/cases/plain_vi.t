# args: check die.prism --prop 'P=? [ F s=7 & d=k ]' --plain-vi
# exit: 2
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s
--- stderr
<--prop>:1:17: error: unknown identifier 'k' (did you mean "d"?)
P=? [ F s=7 & d=k ];
                ^
