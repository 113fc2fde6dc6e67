recur_layer(NAME recur_logic
  SOURCES checker.cpp multi_objective.cpp exact_checker.cpp state_values.cpp session.cpp ltl/formula.cpp ltl/automaton.cpp ltl/ltl_check.cpp
  DEPS recur_lang recur_model_build recur_solve recur_solve_pomdp recur_strategy)
