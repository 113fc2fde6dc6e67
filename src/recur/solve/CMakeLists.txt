recur_layer(NAME recur_solve
  SOURCES graph.cpp scc.cpp equations.cpp quotient.cpp reach.cpp reward.cpp steady.cpp
  DEPS recur_model)
