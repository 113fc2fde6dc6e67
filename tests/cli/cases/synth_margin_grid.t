# args: synth robustness_school.yaml --method grid --margin 1
# exit: 3
--- stdout

--- stderr
unsupported: --margin with --method grid (the POMDP M has no margin; use --method auto, exact or large-scale)
