# args: synth verify_order.yaml --max-contamination 4 --method grid
# exit: 3
--- stdout

--- stderr
unsupported: --max-contamination with --method grid (the POMDP M has no cap; use --method auto, exact or large-scale)
