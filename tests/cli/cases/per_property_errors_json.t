# args: check grow.prism --props mixed.props --const N=2,fast=false --json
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
      "error": "mixed.props:3:7: error: bounds cannot be attached to the X operator (PRISM refuses them too)\nP=? [ X<=2 x=1 ]\n      ^~~~~~~~",
      "exit_code": 2,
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
      "error": "mixed.props:5:7: error: empty time bound [2,1]: no step lies in it\nP=? [ F[2,1] x=N ]\n      ^~~~~~~~~~",
      "exit_code": 2,
      "property": "P=? [ F[2,1] x=N ]"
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
mixed.props:3:7: error: bounds cannot be attached to the X operator (PRISM refuses them too)
P=? [ X<=2 x=1 ]
      ^~~~~~~~
mixed.props:5:7: error: empty time bound [2,1]: no step lies in it
P=? [ F[2,1] x=N ]
      ^~~~~~~~~~
