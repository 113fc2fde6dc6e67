recur_test(NAME recur_base_tests SOURCES bitset_test.cpp rational_test.cpp source_test.cpp edit_distance_test.cpp csv_test.cpp
  DEPS recur_base)
