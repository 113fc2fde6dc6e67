# args: check total_reward.prism --props total_reward.props
# exit: 3
--- stdout
Model: total_reward.prism (mdp)
States: 4 (1 initial)
Transitions: 7
Choices: 6
Build time: <t> s

R{"r"}max=? [ C ]
Result: 4 (+/- 0)
Time: <t> s

R{"r"}<=4 [ C ]
Result: true
Time: <t> s

R{"r"}<4 [ C ]
Result: false
Time: <t> s

R{"loop"}max=? [ C ]
Result: Infinity (+/- 0)
Time: <t> s

R{"r"}min=? [ C ]
Error: unsupported: minimum expected total reward R[C] on an MDP (Rmin=? [ C ], and R>=r or R>r [ C ], which are decided by it), as in PRISM ("not yet supported" in every engine)

R{"r"}>=3 [ C ]
Error: unsupported: minimum expected total reward R[C] on an MDP (Rmin=? [ C ], and R>=r or R>r [ C ], which are decided by it), as in PRISM ("not yet supported" in every engine)
--- stderr
unsupported: minimum expected total reward R[C] on an MDP (Rmin=? [ C ], and R>=r or R>r [ C ], which are decided by it), as in PRISM ("not yet supported" in every engine)
unsupported: minimum expected total reward R[C] on an MDP (Rmin=? [ C ], and R>=r or R>r [ C ], which are decided by it), as in PRISM ("not yet supported" in every engine)
