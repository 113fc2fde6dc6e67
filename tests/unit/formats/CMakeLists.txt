recur_test(NAME recur_formats_tests
  SOURCES rmf_map_test.cpp rmf_import_test.cpp rmf_tasks_test.cpp
  DEPS recur_formats nlohmann_json::nlohmann_json)
