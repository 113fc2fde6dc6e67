# args: sweep s.yaml --gridresolution 2
# exit: 2
--- stdout

--- stderr
recur: error: The following arguments were not expected: 2 --gridresolution (--gridresolution is not an option of `recur sweep`; it is one of check, synth; sweep takes --grid)
