# Exact optimal recurrent schedules (issue 6); joins recur_scenario once the scenario
# layer links it.
recur_layer(NAME recur_scenario_exact
  SOURCES plan_problem.cpp exact_tables.cpp exact_search.cpp exact_check.cpp example_problems.cpp
  DEPS recur_base Threads::Threads)
