recur_test(NAME recur_logic_ltl_tests
  SOURCES ltl_test.cpp
  DEPS recur_logic)
