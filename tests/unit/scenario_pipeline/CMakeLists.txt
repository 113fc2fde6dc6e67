# recur synth's two methods side by side: the exact method (default) against the paper's grid
# method, and the exact method's answers (optimal, infeasible, budget, min robots, Pareto)
# through the pipeline's verification and outputs; the recurrence penalty of M counted under
# R[F t=T] by the engine (issue 3).
recur_test(NAME recur_scenario_method_tests
  SOURCES ../scenario/test_util.cpp method_test.cpp penalty_test.cpp replan_test.cpp
  DEPS recur_scenario_pipeline)
target_include_directories(recur_scenario_method_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../scenario)
