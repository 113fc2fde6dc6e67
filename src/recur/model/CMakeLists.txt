recur_layer(NAME recur_model SOURCES model.cpp DEPS recur_base)
