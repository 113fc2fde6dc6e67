# args: synth robustness_school.yaml --objective robust --max-extra-energy 10pc
# exit: 2
--- stdout

--- stderr
error: --max-extra-energy 10pc: expected a percentage of the margin-0 energy (10%, 12.5%) or an amount of energy (12), not negative
