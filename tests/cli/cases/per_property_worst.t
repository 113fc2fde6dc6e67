# args: check grow.prism --prop "P=? [ F[2,1] x=N ]" --prop "filter(print, P=? [ F x=N ])" --prop "P=? [ F<=2 x=N ]" --const N=2,fast=true --json
# exit: 2
--- stdout
{
  "model": {
    "build_seconds": <t>,
    "choices": 3,
    "initial_states": 1,
    "states": 3,
    "transitions": 5,
    "type": "dtmc"
  },
  "results": [
    {
      "constants": {
        "N": 2,
        "fast": true
      },
      "error": "<--prop>:1:7: error: empty time bound [2,1]: no step lies in it\nP=? [ F[2,1] x=N ];\n      ^~~~~~~~~~",
      "exit_code": 2,
      "property": "P=? [ F[2,1] x=N ]"
    },
    {
      "constants": {
        "N": 2,
        "fast": true
      },
      "error": "unsupported: filter(print, ...)",
      "exit_code": 3,
      "property": "filter(print, P=? [ F x=N ])"
    },
    {
      "constants": {
        "N": 2,
        "fast": true
      },
      "property": "P=? [ F<=2 x=N ]",
      "seconds": <t>,
      "value": 0.81
    }
  ]
}
--- stderr
<--prop>:1:7: error: empty time bound [2,1]: no step lies in it
P=? [ F[2,1] x=N ];
      ^~~~~~~~~~
unsupported: filter(print, ...)
