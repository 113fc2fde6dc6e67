# args: check exact.prism --props exact_steady.props --exact --const p=1/2
# exit: 3
--- stdout
Model: exact.prism (dtmc)
States: 3 (1 initial)
Transitions: 4
Build time: <t> s

S=? [ s=2 ]  [p=1/2]
Error: unsupported: steady-state probabilities (S) in exact mode
--- stderr
unsupported: steady-state probabilities (S) in exact mode
