# The PRISM corpus (../shared/prism-corpus) through the recur binary: zero wrong answers and a
# pass-count floor. Labelled slow: the sanitizer run leaves it out.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME prism_corpus
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_corpus.py $<TARGET_FILE:recur>
          ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(prism_corpus PROPERTIES LABELS "corpus;slow" SKIP_RETURN_CODE 77 TIMEOUT 1200)
