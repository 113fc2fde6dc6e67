recur_test(NAME recur_pomdp_tests
  SOURCES freudenthal_test.cpp fixed_grid_test.cpp corpus_test.cpp case_study_test.cpp
          pomdp_test_models.cpp
  DEPS recur_solve_pomdp)
