# args: synth no-such-file.yaml --explain
# exit: 2
--- stdout

--- stderr
no-such-file.yaml: error: cannot open file: No such file or directory
