recur_layer(NAME recur_solve_pomdp
  SOURCES belief.cpp fixed_grid.cpp freudenthal.cpp grid_engine.cpp intern_table.cpp
          qualitative.cpp validate.cpp
  DEPS recur_model)
