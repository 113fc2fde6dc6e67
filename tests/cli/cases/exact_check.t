# args: check exact.prism --props exact.props --exact --const p=1/3
# exit: 0
--- stdout
Model: exact.prism (dtmc)
States: 3 (1 initial)
Transitions: 4
Build time: <t> s

P=? [ F<=2 s=1 ]  [p=1/3]
Result: 5/9 (exact; ~0.5555555555555556)
Time: <t> s

R{"flips"}=? [ F s=1 ]  [p=1/3]
Result: 3
Time: <t> s

P>=5/9 [ F<=2 s=1 ]  [p=1/3]
Result: true
Time: <t> s

P>5/9 [ F<=2 s=1 ]  [p=1/3]
Result: false
Time: <t> s
--- stderr

