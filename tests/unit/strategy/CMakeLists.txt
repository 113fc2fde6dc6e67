recur_test(NAME recur_strategy_tests SOURCES strategy_test.cpp recheck_test.cpp DEPS recur_strategy)
