# args: check multi.prism --props multi.props --property 4 --json
# exit: 0
--- stdout
{
  "model": {
    "build_seconds": <t>,
    "choices": 5,
    "initial_states": 1,
    "states": 4,
    "transitions": 6,
    "type": "mdp"
  },
  "results": [
    {
      "error_bound": null,
      "note": "no guaranteed error bound",
      "pareto": [
        [
          0.0,
          1.0
        ],
        [
          0.6,
          0.4
        ]
      ],
      "pareto_objectives": [
        "Pmax=? [ F \"A\" ]",
        "Pmax=? [ F \"B\" ]"
      ],
      "property": "multi(Pmax=? [ F \"A\" ], Pmax=? [ F \"B\" ])",
      "seconds": <t>,
      "value": null
    }
  ]
}
--- stderr

