recur_layer(NAME recur_strategy SOURCES strategy.cpp strategy_io.cpp DEPS recur_solve)
