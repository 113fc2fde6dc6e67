# args: synth verify_order.yaml --max-contamination 8.5x
# exit: 2
--- stdout

--- stderr
error: --max-contamination 8.5x: not a whole number >= 0 nor a percentage (a whole number of contamination units, e.g. 4, or a share of each room's threshold, e.g. 80%)
