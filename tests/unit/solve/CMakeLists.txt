recur_test(NAME recur_solve_tests
  SOURCES graph_test.cpp reach_test.cpp reward_test.cpp steady_test.cpp random_test.cpp
  DEPS recur_solve)
