recur_layer(NAME recur_base
  SOURCES error.cpp rational.cpp source.cpp bitset.cpp edit_distance.cpp timer.cpp atomic_file.cpp csv.cpp
  DEPS Threads::Threads
  PRIVATE_DEPS recur_gmp)
