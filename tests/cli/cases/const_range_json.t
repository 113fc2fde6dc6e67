# args: check die.prism --props die_k.props --const K=1:3 --json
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
      "constants": "K=1",
      "property": "P=? [ F s=7 & d=K ]",
      "seconds": <t>,
      "value": 0.16666650772094727
    },
    {
      "constants": "K=2",
      "property": "P=? [ F s=7 & d=K ]",
      "seconds": <t>,
      "value": 0.16666650772094727
    },
    {
      "constants": "K=3",
      "property": "P=? [ F s=7 & d=K ]",
      "seconds": <t>,
      "value": 0.16666650772094727
    }
  ]
}
--- stderr

