# The one wrapper of the packaged LP/MILP solver (COIN-OR CLP and CBC, Debian's
# coinor-libcbc-dev): plan (the large-scale scheduling method) and, later, multi-objective
# model checking use it through linear_program.h; COIN's headers stay in these .cpp files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(COIN_CBC REQUIRED IMPORTED_TARGET cbc osi-clp clp)
# GMP's rationals check LP bases exactly (exact_vertex.cpp).
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
recur_layer(NAME recur_lp
  SOURCES linear_program.cpp column_lp.cpp mip.cpp solve_lp.cpp exact_vertex.cpp
  DEPS recur_base
  PRIVATE_DEPS PkgConfig::COIN_CBC PkgConfig::GMPXX)
