recur_layer(NAME recur_model SOURCES model.cpp state_encoding.cpp valuations.cpp DEPS recur_base)
