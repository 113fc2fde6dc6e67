recur_layer(NAME recur_scenario
  SOURCES scenario.cpp format_number.cpp yaml_reader.cpp generate.cpp simulate.cpp schedule.cpp
          outputs.cpp
  DEPS recur_base
  PRIVATE_DEPS yaml-cpp)

# The pipeline needs the engine; it is its own library so that the reader, the generators and
# the simulator build and test without it.
recur_layer(NAME recur_scenario_pipeline
  SOURCES pipeline.cpp
  DEPS recur_scenario recur_logic)
