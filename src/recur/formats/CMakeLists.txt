# Building maps in (Open-RMF) and schedules out to fleets (Open-RMF task requests).
recur_layer(NAME recur_formats
  SOURCES rmf_map.cpp rmf_import.cpp rmf_tasks.cpp
  DEPS recur_base recur_scenario
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)
