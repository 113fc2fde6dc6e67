recur_layer(NAME recur_scenario
  SOURCES scenario.cpp format_number.cpp yaml_reader.cpp generate.cpp simulate.cpp schedule.cpp
  DEPS recur_base
  PRIVATE_DEPS yaml-cpp)
