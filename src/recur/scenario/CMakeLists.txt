recur_layer(NAME recur_scenario
  SOURCES scenario.cpp format_number.cpp travel.cpp units.cpp yaml_location.cpp yaml_reader.cpp explain_values.cpp exports.cpp generate.cpp simulate.cpp schedule.cpp
          outputs.cpp disturbances_reader.cpp robustness_model.cpp
          robustness.cpp robustness_exact.cpp robustness_outputs.cpp replan_state.cpp
  DEPS recur_base
  PRIVATE_DEPS yaml-cpp)
# The exact robustness analysis bounds its rounding by switching the rounding mode
# (robustness_exact.cpp): the compiler must not assume round-to-nearest there.
set_source_files_properties(robustness_exact.cpp PROPERTIES COMPILE_OPTIONS -frounding-math)

# The pipeline needs the engine; it is its own library so that the reader, the generators and
# the simulator build and test without it.
# The exact search (issue 6) needs only the scenario's data; the pipeline runs both methods.
add_subdirectory(exact)
recur_layer(NAME recur_scenario_pipeline
  SOURCES pipeline.cpp pipeline_exact.cpp pipeline_replan.cpp replan.cpp replan_rooms.cpp replan_outputs.cpp
  DEPS recur_scenario recur_scenario_exact recur_plan recur_logic)
