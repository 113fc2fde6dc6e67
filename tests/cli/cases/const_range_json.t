# args: check die.prism --props die_k.props --const K=1:3 --json
# exit: 0
--- stdout
{
  "results": [
    {
      "constants": {
        "K": 1
      },
      "error_bound": 2.446931546273845e-13,
      "lower": 0.16666666666642196,
      "property": "P=? [ F s=7 & d=K ]",
      "seconds": <t>,
      "upper": 0.16666666666691132,
      "value": 0.16666666666666666
    },
    {
      "constants": {
        "K": 2
      },
      "error_bound": 2.4494295480792516e-13,
      "lower": 0.16666666666642171,
      "property": "P=? [ F s=7 & d=K ]",
      "seconds": <t>,
      "upper": 0.16666666666691157,
      "value": 0.16666666666666666
    },
    {
      "constants": {
        "K": 3
      },
      "error_bound": 2.4494295480792516e-13,
      "lower": 0.16666666666642171,
      "property": "P=? [ F s=7 & d=K ]",
      "seconds": <t>,
      "upper": 0.16666666666691157,
      "value": 0.16666666666666666
    }
  ],
  "runs": [
    {
      "constants": {
        "K": 1
      },
      "model": {
        "build_seconds": <t>,
        "choices": 13,
        "initial_states": 1,
        "states": 13,
        "transitions": 20,
        "type": "dtmc"
      }
    },
    {
      "constants": {
        "K": 2
      },
      "model": {
        "build_seconds": <t>,
        "choices": 13,
        "initial_states": 1,
        "states": 13,
        "transitions": 20,
        "type": "dtmc"
      }
    },
    {
      "constants": {
        "K": 3
      },
      "model": {
        "build_seconds": <t>,
        "choices": 13,
        "initial_states": 1,
        "states": 13,
        "transitions": 20,
        "type": "dtmc"
      }
    }
  ]
}
--- stderr

