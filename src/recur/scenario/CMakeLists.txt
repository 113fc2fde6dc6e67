recur_layer(NAME recur_scenario
  SOURCES scenario.cpp format_number.cpp yaml_reader.cpp explain_values.cpp exports.cpp generate.cpp simulate.cpp schedule.cpp
          outputs.cpp
  DEPS recur_base
  PRIVATE_DEPS yaml-cpp)

# The pipeline needs the engine; it is its own library so that the reader, the generators and
# the simulator build and test without it.
# The exact search (issue 6) needs only the scenario's data; the pipeline runs both methods.
add_subdirectory(exact)
recur_layer(NAME recur_scenario_pipeline
  SOURCES pipeline.cpp pipeline_exact.cpp
  DEPS recur_scenario recur_scenario_exact recur_plan recur_logic)
