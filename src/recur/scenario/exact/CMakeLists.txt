# Exact optimal recurrent schedules (issue 6), built beside the scenario layer.
recur_layer(NAME recur_scenario_exact
  SOURCES plan_problem.cpp exact_tables.cpp exact_search.cpp exact_check.cpp
          example_problems.cpp plan_from_scenario.cpp exact_extras.cpp margin.cpp
          contamination_cap.cpp
  DEPS recur_base recur_scenario Threads::Threads)
