# args: synth robustness_school.yaml --objective robust --margin 1
# exit: 2
--- stdout

--- stderr
error: --objective robust chooses the margin itself, without --margin
