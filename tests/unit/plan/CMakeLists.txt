recur_test(NAME recur_plan_tests
  SOURCES cover_windows_test.cpp large_scale_test.cpp neighbourhood_test.cpp row_cuts_test.cpp start_state_test.cpp time_expanded_test.cpp visit_cuts_test.cpp warm_start_test.cpp
  DEPS recur_plan)
