recur_test(NAME recur_report_tests
  SOURCES sweep_test.cpp check_results_test.cpp robustness_view_test.cpp
  DEPS recur_report recur_scenario)

# End-to-end tests through the recur executable (build the `recur` target first), on a reduced
# sweep grid of examples/reduced.yaml and on synth --objective pareto folders of it; artefacts
# (sweep folders, reports, the screenshot) stay in the build folder under report-artefacts/.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/report-artefacts)
  foreach(part kill shard report pareto regions)
    add_test(NAME sweep_cli_${part}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.py
              $<TARGET_FILE:recur> ${PROJECT_SOURCE_DIR} ${_work}/${part} ${part})
    set_tests_properties(sweep_cli_${part} PROPERTIES LABELS cli TIMEOUT 120)
  endforeach()
  add_test(NAME report_chromium
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/chromium_test.py
            $<TARGET_FILE:recur> ${PROJECT_SOURCE_DIR} ${_work}/chromium)
  set_tests_properties(report_chromium PROPERTIES LABELS cli TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
