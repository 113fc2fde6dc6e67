# recur's own models with PRISM-style // RESULT: annotations.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME regression_results
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_regression.py $<TARGET_FILE:recur>)
set_tests_properties(regression_results PROPERTIES LABELS regression)
