recur_layer(NAME recur_model_io SOURCES explicit_export.cpp DEPS recur_model)
