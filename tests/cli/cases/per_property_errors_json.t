# args: check grow.prism --props mixed.props --const N=2,fast=false --json
# exit: 3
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
        "fast": false
      },
      "property": "P=? [ F<=2 x=N ]",
      "seconds": <t>,
      "value": 0.25
    },
    {
      "constants": {
        "N": 2,
        "fast": false
      },
      "error": "unsupported: time-bounded X",
      "exit_code": 3,
      "property": "P=? [ X<=2 x=1 ]"
    },
    {
      "constants": {
        "N": 2,
        "fast": false
      },
      "error_bound": 0.0,
      "lower": 1.0,
      "property": "P=? [ F x=N ]",
      "seconds": <t>,
      "upper": 1.0,
      "value": 1.0
    },
    {
      "constants": {
        "N": 2,
        "fast": false
      },
      "property": "P=? [ F[2,1] x=N ]",
      "seconds": <t>,
      "value": 0.0
    },
    {
      "constants": {
        "N": 2,
        "fast": false
      },
      "property": "P=? [ x=0 U<=3 x=N ]",
      "seconds": <t>,
      "value": 0.0
    }
  ]
}
--- stderr
unsupported: time-bounded X
