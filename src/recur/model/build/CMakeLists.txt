recur_layer(NAME recur_model_build SOURCES state_store.cpp concurrent_store.cpp generator.cpp parallel.cpp builder.cpp DEPS recur_lang recur_model)
