# args: check die.prism --props die.props --json
# exit: 0
--- stdout
{
  "model": {
    "build_seconds": <t>,
    "choices": 13,
    "initial_states": 1,
    "states": 13,
    "transitions": 20,
    "type": "dtmc"
  },
  "results": [
    {
      "error_bound": 2.446931546273845e-13,
      "lower": 0.16666666666642196,
      "name": "one",
      "property": "P=? [ F s=7 & d=k ]",
      "seconds": <t>,
      "upper": 0.16666666666691132,
      "value": 0.16666666666666666
    },
    {
      "property": "1 - \"one\"",
      "seconds": <t>,
      "value": 0.8333333333333334
    },
    {
      "property": "P>=1 [ F \"done\" ]",
      "seconds": <t>,
      "value": true
    },
    {
      "error_bound": 3.7840841571323836e-12,
      "lower": 3.6666666666628824,
      "property": "R{\"coin_flips\"}=? [ F \"done\" ]",
      "seconds": <t>,
      "upper": 3.66666666667045,
      "value": 3.6666666666666665
    }
  ]
}
--- stderr

