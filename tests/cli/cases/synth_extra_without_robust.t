# args: synth robustness_school.yaml --max-extra-energy 5
# exit: 2
--- stdout

--- stderr
error: --max-extra-energy needs --objective robust
