# args: check rare_event.prism --props rare_event.props --property 1 --json
# exit: 0
--- stdout
{
  "model": {
    "build_seconds": <t>,
    "choices": 2,
    "initial_states": 1,
    "states": 2,
    "transitions": 3,
    "type": "dtmc"
  },
  "results": [
    {
      "exact_retry": true,
      "property": "R{\"cost\"}>=0.99 [ F \"done\" ]",
      "seconds": <t>,
      "value": true
    }
  ]
}
--- stderr
note: R{"cost"}>=0.99 [ F "done" ]: deciding >= 0.99: the certified bounds [1e-13, 4.9972] of the value in state (done=false) contain the bound, also after a more precise solve in double arithmetic; checked again in exact rational arithmetic (as with --exact)
