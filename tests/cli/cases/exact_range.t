# args: check exact.prism --prop 'P=? [ F<=2 s=1 ]' --exact --const p=0:1/4:1/2
# exit: 0
--- stdout
Constants: p=0
Model: exact.prism (dtmc)
States: 1 (1 initial)
Transitions: 1
Build time: <t> s

P=? [ F<=2 s=1 ]  [p=0]
Result: 0
Time: <t> s

Constants: p=1/4
Model: exact.prism (dtmc)
States: 3 (1 initial)
Transitions: 4
Build time: <t> s

P=? [ F<=2 s=1 ]  [p=1/4]
Result: 7/16 (exact; ~0.4375)
Time: <t> s

Constants: p=1/2
Model: exact.prism (dtmc)
States: 3 (1 initial)
Transitions: 4
Build time: <t> s

P=? [ F<=2 s=1 ]  [p=1/2]
Result: 3/4 (exact; ~0.75)
Time: <t> s
--- stderr

