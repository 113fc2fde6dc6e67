recur_layer(NAME recur_solve
  SOURCES multi_objective.cpp graph.cpp scc.cpp equations.cpp block_iteration.cpp block_schedule.cpp profile_lu.cpp policy_iteration.cpp certify.cpp interval_update.cpp quotient.cpp reach.cpp reward.cpp steady.cpp bounded_ctl.cpp
          exact/linear_solve.cpp exact/exact_solve.cpp
  DEPS recur_model recur_lp Threads::Threads)
