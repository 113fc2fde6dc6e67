# args: check die.prism --prop 'P=? [ F s=7 & d=6 ]' --prop '-2^2' --prop '(1+1)*3'
# exit: 0
--- stdout
Model: die.prism (dtmc)
States: 13 (1 initial)
Transitions: 20
Build time: <t> s

P=? [ F s=7 & d=6 ]
Result: 0.16666666666666666 (+/- 2.45e-13)
Time: <t> s

-2^2
Result: 4
Time: <t> s

(1+1)*3
Result: 6
Time: <t> s
--- stderr

