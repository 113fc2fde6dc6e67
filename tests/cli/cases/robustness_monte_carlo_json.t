# args: robustness robustness_school.yaml --schedule robustness_school.csv --method monte-carlo --samples 2000 --seed 3 --json
# exit: 0
--- stdout
{
  "scenario": "school-two-robots",
  "method": "monte-carlo",
  "why": "",
  "periods": 1,
  "disturbed": true,
  "samples": 2000,
  "seed": 3,
  "confidence": 0.99,
  "requirements": [
    {"id": "MOVE", "subject": "B1", "first_period": {"value": 0.1205, "lower": 0.1029932954118581, "upper": 0.1405163223211462}, "all_periods": {"value": 0.1205, "lower": 0.1029932954118581, "upper": 0.1405163223211462}},
    {"id": "MOVE", "subject": "B2", "first_period": {"value": 0.1205, "lower": 0.1029932954118581, "upper": 0.1405163223211462}, "all_periods": {"value": 0.1205, "lower": 0.1029932954118581, "upper": 0.1405163223211462}},
    {"id": "FR", "subject": "B1", "first_period": {"value": 0.001, "lower": 0.00019525350237183927, "upper": 0.005104612765794506}, "all_periods": {"value": 0.001, "lower": 0.00019525350237183927, "upper": 0.005104612765794506}},
    {"id": "FR", "subject": "B2", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "omegaR", "subject": "B1", "first_period": {"value": 0.001, "lower": 0.00019525350237183927, "upper": 0.005104612765794506}, "all_periods": {"value": 0.001, "lower": 0.00019525350237183927, "upper": 0.005104612765794506}},
    {"id": "omegaR", "subject": "B2", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "omegaC", "subject": "R1", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "omegaC", "subject": "R2", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "omegaC", "subject": "R3", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "omegaC", "subject": "R4", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "omegaC", "subject": "R5", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "BC", "subject": "B1", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "BC", "subject": "B2", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "CT", "subject": "R1", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "CT", "subject": "R2", "first_period": {"value": 0.113, "lower": 0.09602997418721405, "upper": 0.13252924073418956}, "all_periods": {"value": 0.113, "lower": 0.09602997418721405, "upper": 0.13252924073418956}},
    {"id": "CT", "subject": "R3", "first_period": {"value": 0.1085, "lower": 0.09186395423207422, "upper": 0.12772501900236893}, "all_periods": {"value": 0.1085, "lower": 0.09186395423207422, "upper": 0.12772501900236893}},
    {"id": "CT", "subject": "R4", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "CT", "subject": "R5", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "UT", "subject": "R1", "first_period": {"value": 0.123, "lower": 0.10531965467069779, "upper": 0.1431734306661734}, "all_periods": {"value": 0.123, "lower": 0.10531965467069779, "upper": 0.1431734306661734}},
    {"id": "UT", "subject": "R2", "first_period": {"value": 0.0035, "lower": 0.0013697651277171726, "upper": 0.008913568744316074}, "all_periods": {"value": 0.0035, "lower": 0.0013697651277171726, "upper": 0.008913568744316074}},
    {"id": "UT", "subject": "R3", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "UT", "subject": "R4", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "UT", "subject": "R5", "first_period": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}, "all_periods": {"value": 0, "lower": 0, "upper": 0.0033064792266195844}},
    {"id": "safety", "subject": "all", "first_period": {"value": 0.252, "lower": 0.227841405615707, "upper": 0.2777986080806963}, "all_periods": {"value": 0.252, "lower": 0.227841405615707, "upper": 0.2777986080806963}},
    {"id": "any", "subject": "all", "first_period": {"value": 0.252, "lower": 0.227841405615707, "upper": 0.2777986080806963}, "all_periods": {"value": 0.252, "lower": 0.227841405615707, "upper": 0.2777986080806963}}
  ],
  "rooms": [
    {"room": "R1", "threshold": 12, "nominal_worst": 5, "slack_steps": 6, "expected_worst_first_period": {"value": 5.1865, "lower": 5.132005369883538, "upper": 5.240994630116461}, "expected_worst_all_periods": {"value": 5.1865, "lower": 5.132005369883538, "upper": 5.240994630116461}, "expected_slack_first_period": {"value": 5.8135, "lower": 5.759005369883539, "upper": 5.867994630116462}, "expected_slack_all_periods": {"value": 5.8135, "lower": 5.759005369883539, "upper": 5.867994630116462}, "least_slack_first_period": 2, "least_slack_all_periods": 2,
     "fan": [[1, 1, 1, 1, 1, 1], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [0, 0, 0, 0, 2, 0.177], [1, 1, 1, 1, 3, 1.1215], [0, 0, 0, 0, 4, 0.3065], [1, 1, 1, 1, 3, 1.2115], [0, 2, 2, 2, 2, 1.9725], [1, 3, 3, 3, 3, 2.946], [0, 4, 4, 4, 4, 3.629], [1, 5, 5, 5, 5, 4.6085], [0, 0, 0, 0, 6, 0.4845], [1, 1, 1, 1, 7, 1.388], [0, 0, 0, 0, 6, 0.5085], [1, 1, 1, 1, 3, 1.3555], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 0.9845], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 0.997], [2, 2, 2, 2, 2, 1.988], [3, 3, 3, 3, 3, 2.982], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1]]},
    {"room": "R2", "threshold": 12, "nominal_worst": 11, "slack_steps": 0, "expected_worst_first_period": {"value": 11.113, "lower": 11.094760551012758, "upper": 11.131239448987241}, "expected_worst_all_periods": {"value": 11.113, "lower": 11.094760551012758, "upper": 11.131239448987241}, "expected_slack_first_period": {"value": -0.113, "lower": -0.13123944898724077, "upper": -0.09476055101275925}, "expected_slack_all_periods": {"value": -0.113, "lower": -0.13123944898724077, "upper": -0.09476055101275925}, "least_slack_first_period": -1, "least_slack_all_periods": -1,
     "fan": [[6, 6, 6, 6, 6, 6], [7, 7, 7, 7, 7, 7], [8, 8, 8, 8, 8, 8], [9, 9, 9, 9, 9, 9], [10, 10, 10, 10, 10, 10], [11, 11, 11, 11, 11, 11], [0, 0, 0, 0, 12, 1.356], [1, 1, 1, 1, 12, 2.021], [2, 2, 2, 2, 12, 2.6985], [3, 3, 3, 3, 12, 3.485], [0, 4, 4, 4, 4, 3.743], [1, 5, 5, 5, 5, 4.7295], [2, 6, 6, 6, 6, 5.7105], [3, 7, 7, 7, 7, 6.6805], [4, 8, 8, 8, 8, 7.6285], [5, 9, 9, 9, 9, 8.6285], [6, 10, 10, 10, 10, 9.6285], [7, 11, 11, 11, 11, 10.6285], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [2, 2, 2, 2, 2, 2], [3, 3, 3, 3, 3, 3], [4, 4, 4, 4, 4, 4], [5, 5, 5, 5, 5, 5], [6, 6, 6, 6, 6, 6]]},
    {"room": "R3", "threshold": 12, "nominal_worst": 11, "slack_steps": 0, "expected_worst_first_period": {"value": 11.1085, "lower": 11.090582136434074, "upper": 11.126417863565925}, "expected_worst_all_periods": {"value": 11.1085, "lower": 11.090582136434074, "upper": 11.126417863565925}, "expected_slack_first_period": {"value": -0.1085, "lower": -0.12641786356592488, "upper": -0.09058213643407512}, "expected_slack_all_periods": {"value": -0.1085, "lower": -0.12641786356592488, "upper": -0.09058213643407512}, "least_slack_first_period": -1, "least_slack_all_periods": -1,
     "fan": [[10, 10, 10, 10, 10, 10], [11, 11, 11, 11, 11, 11], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [2, 2, 2, 2, 2, 2], [3, 3, 3, 3, 3, 3], [4, 4, 4, 4, 4, 4], [5, 5, 5, 5, 5, 5], [6, 6, 6, 6, 6, 6], [7, 7, 7, 7, 7, 7], [8, 8, 8, 8, 8, 8], [9, 9, 9, 9, 9, 9], [10, 10, 10, 10, 10, 10], [11, 11, 11, 11, 11, 11], [0, 0, 0, 0, 12, 1.302], [1, 1, 1, 1, 12, 2.0255], [2, 2, 2, 2, 12, 2.769], [3, 3, 3, 3, 12, 3.508], [0, 4, 4, 4, 4, 3.764], [1, 5, 5, 5, 5, 4.7425], [2, 6, 6, 6, 6, 5.71], [3, 7, 7, 7, 7, 6.6795], [4, 8, 8, 8, 8, 7.627], [5, 9, 9, 9, 9, 8.6265], [6, 10, 10, 10, 10, 9.62]]},
    {"room": "R4", "threshold": 12, "nominal_worst": 11, "slack_steps": 0, "expected_worst_first_period": {"value": 11, "lower": 11, "upper": 11}, "expected_worst_all_periods": {"value": 11, "lower": 11, "upper": 11}, "expected_slack_first_period": {"value": 0, "lower": 0, "upper": 0}, "expected_slack_all_periods": {"value": 0, "lower": 0, "upper": 0}, "least_slack_first_period": 0, "least_slack_all_periods": 0,
     "fan": [[2, 2, 2, 2, 2, 2], [3, 3, 3, 3, 3, 3], [4, 4, 4, 4, 4, 4], [5, 5, 5, 5, 5, 5], [6, 6, 6, 6, 6, 6], [7, 7, 7, 7, 7, 7], [8, 8, 8, 8, 8, 8], [9, 9, 9, 9, 9, 9], [10, 10, 10, 10, 10, 10], [11, 11, 11, 11, 11, 11], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [2, 2, 2, 2, 2, 2], [3, 3, 3, 3, 3, 3], [4, 4, 4, 4, 4, 4], [5, 5, 5, 5, 5, 5], [6, 6, 6, 6, 6, 6], [7, 7, 7, 7, 7, 7], [8, 8, 8, 8, 8, 8], [9, 9, 9, 9, 9, 9], [10, 10, 10, 10, 10, 10], [11, 11, 11, 11, 11, 11], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [2, 2, 2, 2, 2, 2]]},
    {"room": "R5", "threshold": 24, "nominal_worst": 11, "slack_steps": 12, "expected_worst_first_period": {"value": 11, "lower": 11, "upper": 11}, "expected_worst_all_periods": {"value": 11, "lower": 11, "upper": 11}, "expected_slack_first_period": {"value": 12, "lower": 12, "upper": 12}, "expected_slack_all_periods": {"value": 12, "lower": 12, "upper": 12}, "least_slack_first_period": 12, "least_slack_all_periods": 12,
     "fan": [[3, 3, 3, 3, 3, 3], [4, 4, 4, 4, 4, 4], [5, 5, 5, 5, 5, 5], [6, 6, 6, 6, 6, 6], [7, 7, 7, 7, 7, 7], [8, 8, 8, 8, 8, 8], [9, 9, 9, 9, 9, 9], [10, 10, 10, 10, 10, 10], [11, 11, 11, 11, 11, 11], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [2, 2, 2, 2, 2, 2], [3, 3, 3, 3, 3, 3], [4, 4, 4, 4, 4, 4], [5, 5, 5, 5, 5, 5], [6, 6, 6, 6, 6, 6], [7, 7, 7, 7, 7, 7], [8, 8, 8, 8, 8, 8], [9, 9, 9, 9, 9, 9], [0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1], [2, 2, 2, 2, 2, 2], [3, 3, 3, 3, 3, 3]]}
  ],
  "robots": [
    {"robot": "B1", "capacity": 4, "nominal_least_charge": 1, "slack_steps": 0},
    {"robot": "B2", "capacity": 4, "nominal_least_charge": 1, "slack_steps": 0}
  ]
}
--- stderr

