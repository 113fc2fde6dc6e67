# The large-scale planning method (column generation on CLP/CBC through recur_lp). It reads
# the scenario's plain planning data (PlanProblem) and checks its schedules with the exact
# method's independent check_schedule; the pipeline in scenario/ runs it.
recur_layer(NAME recur_plan
  SOURCES count_rows.cpp cover_windows.cpp robot_pricing.cpp master_problem.cpp neighbourhood.cpp large_scale.cpp patrol.cpp explain.cpp row_cuts.cpp subgradient.cpp time_expanded.cpp visit_cuts.cpp warm_start.cpp
  DEPS recur_base recur_lp recur_scenario_exact Threads::Threads)
