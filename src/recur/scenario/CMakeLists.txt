recur_layer(NAME recur_scenario
  SOURCES scenario.cpp
  DEPS recur_base
  PRIVATE_DEPS yaml-cpp)
