recur_test(NAME recur_logic_tests SOURCES session_test.cpp multi_objective_test.cpp temporal_bounds_test.cpp DEPS recur_logic)
