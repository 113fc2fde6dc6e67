recur_layer(NAME recur_model_build SOURCES state_store.cpp builder.cpp DEPS recur_lang recur_model)
