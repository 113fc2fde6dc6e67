# args: check exact.prism --props exact.props --exact --const p=1/3 --json
# exit: 0
--- stdout
{
  "model": {
    "build_seconds": <t>,
    "choices": 3,
    "exact": true,
    "initial_states": 1,
    "states": 3,
    "transitions": 4,
    "type": "dtmc"
  },
  "results": [
    {
      "approx": 0.5555555555555556,
      "constants": {
        "p": "1/3"
      },
      "exact": true,
      "property": "P=? [ F<=2 s=1 ]",
      "seconds": <t>,
      "value": "5/9"
    },
    {
      "approx": 3.0,
      "constants": {
        "p": "1/3"
      },
      "exact": true,
      "property": "R{\"flips\"}=? [ F s=1 ]",
      "seconds": <t>,
      "value": "3"
    },
    {
      "constants": {
        "p": "1/3"
      },
      "property": "P>=5/9 [ F<=2 s=1 ]",
      "seconds": <t>,
      "value": true
    },
    {
      "constants": {
        "p": "1/3"
      },
      "property": "P>5/9 [ F<=2 s=1 ]",
      "seconds": <t>,
      "value": false
    }
  ]
}
--- stderr

