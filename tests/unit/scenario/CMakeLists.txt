recur_test(NAME recur_scenario_tests
  SOURCES test_util.cpp yaml_reader_test.cpp generate_test.cpp simulate_test.cpp golden_test.cpp
          schedule_test.cpp robustness_test.cpp travel_test.cpp units_test.cpp
  DEPS recur_scenario)

recur_test(NAME recur_scenario_pipeline_tests
  SOURCES test_util.cpp pipeline_test.cpp
  DEPS recur_scenario_pipeline)
