# args: check exact.prism --props exact.props --const p=1/3 --property 1
# exit: 0
--- stdout
Model: exact.prism (dtmc)
States: 3 (1 initial)
Transitions: 4
Build time: <t> s

P=? [ F<=2 s=1 ]  [p=1/3]
Result: 0.5555555555555556
Time: <t> s
--- stderr

