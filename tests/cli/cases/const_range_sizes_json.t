# args: check grow.prism --prop "P=? [ F<=2 x=N ]" --const N=2:3,fast=true --json
# exit: 0
--- stdout
{
  "results": [
    {
      "constants": {
        "N": 2,
        "fast": true
      },
      "property": "P=? [ F<=2 x=N ]",
      "seconds": <t>,
      "value": 0.81
    },
    {
      "constants": {
        "N": 3,
        "fast": true
      },
      "property": "P=? [ F<=2 x=N ]",
      "seconds": <t>,
      "value": 0.0
    }
  ],
  "runs": [
    {
      "constants": {
        "N": 2,
        "fast": true
      },
      "model": {
        "build_seconds": <t>,
        "choices": 3,
        "initial_states": 1,
        "states": 3,
        "transitions": 5,
        "type": "dtmc"
      }
    },
    {
      "constants": {
        "N": 3,
        "fast": true
      },
      "model": {
        "build_seconds": <t>,
        "choices": 4,
        "initial_states": 1,
        "states": 4,
        "transitions": 7,
        "type": "dtmc"
      }
    }
  ]
}
--- stderr

