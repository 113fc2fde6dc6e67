# args: check die.prism --prop 'P=? [ F "don" ]'
# exit: 2
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

P=? [ F "don" ]
Error: <--prop>:1:9: error: unknown label "don" (did you mean "done"?)
--- stderr
<--prop>:1:9: error: unknown label "don" (did you mean "done"?)
P=? [ F "don" ];
        ^~~~~
