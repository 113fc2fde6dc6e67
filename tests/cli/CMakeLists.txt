# Golden tests of the recur binary: each cases/*.t gives the command line, the exit code and
# the expected stdout and stderr (timings masked); run-golden.sh diffs them.
file(GLOB recur_cli_cases RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/cases ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.t)
foreach(case IN LISTS recur_cli_cases)
  add_test(NAME cli/${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-golden.sh $<TARGET_FILE:recur>
                   ${CMAKE_CURRENT_SOURCE_DIR}/cases/${case})
  set_tests_properties(cli/${case} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# Limits (exit 4) and SIGKILL during output.
add_test(NAME cli/limits_and_kill
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/limits_and_kill.sh $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(cli/limits_and_kill PROPERTIES LABELS "cli;slow" TIMEOUT 120)

# File and folder names with line breaks, quotes and a leading '-' (issue 11).
add_test(NAME cli/unsafe_paths
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/unsafe_paths.sh $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/unsafe_paths PROPERTIES LABELS cli TIMEOUT 120 SKIP_RETURN_CODE 77)

# The large-scale method and --method auto on generated buildings (issue 12).
add_test(NAME cli/large_scale
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/large_scale.py $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/large_scale PROPERTIES LABELS "cli;slow" TIMEOUT 180)

# `recur replan` on a generated 60-room building: the large-scale method from a start state
# (issue 16).
add_test(NAME cli/replan_large
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/replan_large.py $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/replan_large PROPERTIES LABELS "cli;slow" TIMEOUT 240)

# Issue 11 (part 2): crashes, lost data, exit codes and limits on untrusted inputs, one test per
# part (exit 77 = the part cannot run on this machine, e.g. no private tmpfs for the full disk).
foreach(part pr report merge sweep70 disk exact_range flood formulas model_limits grid_memory)
  add_test(NAME cli/trust_inputs_${part}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trust_inputs.sh $<TARGET_FILE:recur>
                   ${PROJECT_SOURCE_DIR} ${part})
  set_tests_properties(cli/trust_inputs_${part} PROPERTIES LABELS cli TIMEOUT 120
                       SKIP_RETURN_CODE 77)
  if(RECUR_SANITIZE)
    set_tests_properties(cli/trust_inputs_${part} PROPERTIES ENVIRONMENT RECUR_SANITIZED=1)
  endif()
endforeach()

# Schedules out (issue 15): clock-time CSV, iCalendar read back by Python's icalendar, waypoints.
add_test(NAME cli/exports
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/exports.py $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/exports PROPERTIES LABELS cli TIMEOUT 120 SKIP_RETURN_CODE 77)

# check --out DIR and report on a check folder: results.json, Pareto curves, pictures (issue 14).
add_test(NAME cli/check_out
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_out.py $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/check-out-artefacts)
set_tests_properties(cli/check_out PROPERTIES LABELS cli TIMEOUT 120 SKIP_RETURN_CODE 77)
# Messages people read (issue 15 item 5): Pareto points as files, --max-contamination, the
# report of an infeasible folder, --progress when stderr is a file.
add_test(NAME cli/messages
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/messages.py $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/messages PROPERTIES LABELS cli TIMEOUT 180)
# Open-RMF in and out (issue 15 items 3-4): each demo map imports and synthesises to a
# verified schedule; the task requests have rmf_api_msgs' shape. One test per map.
foreach(map office clinic hotel airport_terminal)
  add_test(NAME cli/rmf_${map}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/rmf.py $<TARGET_FILE:recur>
                   ${PROJECT_SOURCE_DIR} ${map})
  set_tests_properties(cli/rmf_${map} PROPERTIES LABELS "cli;slow" TIMEOUT 900)
endforeach()

# Real units (issue 15 item 2): travel time, rate 0, per-hour units, windows across midnight
# and weekday timetables through the exact, large-scale and grid methods, each verified.
add_test(NAME cli/real_units
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/real_units.py $<TARGET_FILE:recur>)
set_tests_properties(cli/real_units PROPERTIES LABELS cli TIMEOUT 180)
# synth --objective robust on the school (issue 16, item 3): the margins tried and the claim.
add_test(NAME cli/synth_robust
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/synth_robust.py $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/synth_robust PROPERTIES LABELS cli TIMEOUT 180)
# Small awkward buildings (issue 12, the clinic): infeasibility proved by the time-expanded MILP
# with the batteries' budget as the reason, and a verified schedule with a third robot.
add_test(NAME cli/clinic
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/clinic.py $<TARGET_FILE:recur>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli/clinic PROPERTIES LABELS "cli;slow" TIMEOUT 600)
