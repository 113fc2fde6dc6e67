recur_test(NAME recur_model_build_tests
  SOURCES blocks_test.cpp builder_test.cpp parallel_test.cpp explicit_export_test.cpp state_store_test.cpp valuations_test.cpp probabilities_test.cpp
  DEPS recur_model_build recur_model_io recur_lang)
