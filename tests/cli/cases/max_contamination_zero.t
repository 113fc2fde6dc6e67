# args: synth verify_order.yaml --max-contamination 0%
# exit: 2
--- stdout

--- stderr
error: --max-contamination 0%: a share must be more than 0% and at most 100% (a whole number of contamination units, e.g. 4, or a share of each room's threshold, e.g. 80%)
