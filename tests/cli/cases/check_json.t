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
      "name": "one",
      "property": "P=? [ F s=7 & d=k ]",
      "seconds": <t>,
      "value": 0.16666650772094727
    },
    {
      "property": "1 - \"one\"",
      "seconds": <t>,
      "value": 0.8333334922790527
    },
    {
      "property": "P>=1 [ F \"done\" ]",
      "seconds": <t>,
      "value": true
    },
    {
      "property": "R{\"coin_flips\"}=? [ F \"done\" ]",
      "seconds": <t>,
      "value": 3.6666650772094727
    }
  ]
}
--- stderr

