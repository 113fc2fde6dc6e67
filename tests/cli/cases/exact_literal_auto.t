# args: check exact_literal.prism --props exact_literal.props
# exit: 0
--- stdout
Model: exact_literal.prism (dtmc)
States: 3 (1 initial)
Transitions: 4
Build time: <t> s

P=? [ F s=1 ]
Result: 1/4 (exact; ~0.25)
Time: <t> s
--- stderr
exact_literal.prism:5:25: warning: this decimal literal has more digits than a double holds: checking in exact rational arithmetic (as with --exact)
const double p = (1/3 = 0.333333333333333333333333 ? 1/2 : 1/4);
                        ^~~~~~~~~~~~~~~~~~~~~~~~~~
