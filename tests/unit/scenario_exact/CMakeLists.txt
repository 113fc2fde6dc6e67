# The exact search builds as its own library until the scenario layer's CMakeLists adds it.
if(NOT TARGET recur_scenario_exact)
  add_subdirectory(${PROJECT_SOURCE_DIR}/src/recur/scenario/exact
                   ${PROJECT_BINARY_DIR}/src/recur/scenario/exact)
endif()
recur_test(NAME recur_scenario_exact_tests
  SOURCES exact_search_test.cpp scenario_bridge_test.cpp contamination_cap_test.cpp start_state_test.cpp
          determinism_test.cpp
  DEPS recur_scenario_exact)
