# The malformed-input corpus: every case in cases.tsv (name, exit code, command, first line of
# stderr) is one ctest. None may crash, hang (timeout) or exit 0; each prints a located error.
# cases/ was written by generate-cases.py (models, properties) and generate-scenario-cases.py
# (scenarios, schedules); cases.tsv holds the reviewed expectations.
# Scenarios are cases/*.yaml and bad schedules cases/*.csv (generate-scenario-cases.py); the
# valid files the cases are checked against, base.nm and base.yml, match no pattern.
file(GLOB recur_bad_input_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/cases
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.prism ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.props
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.csv)
foreach(name IN LISTS recur_bad_input_files)
  add_test(NAME bad_input/${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-case.sh $<TARGET_FILE:recur>
                   ${CMAKE_CURRENT_SOURCE_DIR}/cases.tsv ${name})
  set_tests_properties(bad_input/${name} PROPERTIES LABELS bad_input TIMEOUT 30)
endforeach()
# The error catalogue in docs/ is generated from this table and must match it.
add_test(NAME bad_input/error_catalogue
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/error-catalogue.py --check)
