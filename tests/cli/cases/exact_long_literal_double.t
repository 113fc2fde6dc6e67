# args: check exact.prism --props exact_long_prop.props --const p=1/3
# exit: 3
--- stdout
Model: exact.prism (dtmc)
States: 3 (1 initial)
Transitions: 4
Build time: <t> s

P=? [ F s=1 ] = 0.3333333333333333333333  [p=1/3]
Error: unsupported: the decimal literal 0.3333333333333333333333 has more digits than a double holds (exact arithmetic: recur check --exact, PRISM's -exact)
--- stderr
unsupported: the decimal literal 0.3333333333333333333333 has more digits than a double holds (exact arithmetic: recur check --exact, PRISM's -exact)
