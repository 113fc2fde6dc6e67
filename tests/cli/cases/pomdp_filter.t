# args: check pomdp_filter.prism --prop 'Pmin=? [ F t=1 ]' --prop 'filter(state, Pmin=? [ F t=1 ], s=2&t=0)' --prop 'filter(max, Pmax=? [ F t=1 ], s=2&t=0)' --prop 'filter(min, Pmax=? [ F t=1 ], s=2&t=0)' --json
# exit: 0
--- stdout
{
  "model": {
    "build_seconds": <t>,
    "choices": 4,
    "initial_states": 1,
    "observations": 2,
    "states": 4,
    "transitions": 6,
    "type": "pomdp"
  },
  "results": [
    {
      "grid": {
        "grid_points": 66,
        "iterations": 3,
        "observations": 1,
        "resolution": 10,
        "strategy_states": 3
      },
      "property": "Pmin=? [ F t=1 ]",
      "seconds": <t>,
      "value": {
        "lower": 0.1,
        "upper": 0.1
      }
    },
    {
      "grid": {
        "grid_points": 66,
        "iterations": 3,
        "observations": 1,
        "resolution": 10,
        "strategy_states": 3
      },
      "property": "filter(state, Pmin=? [ F t=1 ], s=2&t=0)",
      "seconds": <t>,
      "value": {
        "lower": 0.3,
        "upper": 0.3
      }
    },
    {
      "grid": {
        "grid_points": 66,
        "iterations": 3,
        "observations": 1,
        "resolution": 10,
        "strategy_states": 3
      },
      "property": "filter(max, Pmax=? [ F t=1 ], s=2&t=0)",
      "seconds": <t>,
      "value": {
        "lower": 0.3,
        "upper": 0.3
      }
    },
    {
      "grid": {
        "grid_points": 66,
        "iterations": 3,
        "observations": 1,
        "resolution": 10,
        "strategy_states": 3
      },
      "property": "filter(min, Pmax=? [ F t=1 ], s=2&t=0)",
      "seconds": <t>,
      "value": {
        "lower": 0.3,
        "upper": 0.3
      }
    }
  ]
}
--- stderr

