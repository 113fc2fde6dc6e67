# args: check rare_event.prism --props rare_event.props
# exit: 3
--- stdout
Model: rare_event.prism (dtmc)
States: 2 (1 initial)
Transitions: 3
Build time: <t> s

R{"cost"}>=0.99 [ F "done" ]
Result: true
Time: <t> s

R{"cost"}<1 [ F "done" ]
Result: false
Time: <t> s

R{"cost"}>=0.99 [ F (X "done") ]
Error: unsupported: deciding >= 0.99: the certified bounds [1e-13, 4.9972] of the value in state (done=false) contain the bound, also after a more precise solve in double arithmetic, and exact arithmetic cannot check this property either (LTL path formulas (temporal operators nested inside P or R) in exact mode)
--- stderr
note: R{"cost"}>=0.99 [ F "done" ]: deciding >= 0.99: the certified bounds [1e-13, 4.9972] of the value in state (done=false) contain the bound, also after a more precise solve in double arithmetic; checked again in exact rational arithmetic (as with --exact)
note: R{"cost"}<1 [ F "done" ]: deciding < 1: the certified bounds [1e-13, 4.9972] of the value in state (done=false) contain the bound, also after a more precise solve in double arithmetic; checked again in exact rational arithmetic (as with --exact)
unsupported: deciding >= 0.99: the certified bounds [1e-13, 4.9972] of the value in state (done=false) contain the bound, also after a more precise solve in double arithmetic, and exact arithmetic cannot check this property either (LTL path formulas (temporal operators nested inside P or R) in exact mode)
