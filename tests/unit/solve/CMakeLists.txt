# The exact rational reference of exact_test.cpp (exact_rational.*, rational_models.*) is
# test-only; it needs GMP's C++ interface (Debian: libgmp-dev, in tools/quickstart.sh).
# Found by hand rather than through pkg-config, which a fresh machine may lack.
find_path(GMPXX_INCLUDE_DIR gmpxx.h)
find_library(GMPXX_LIBRARY gmpxx)
find_library(GMP_LIBRARY gmp)
if(NOT GMPXX_INCLUDE_DIR OR NOT GMPXX_LIBRARY OR NOT GMP_LIBRARY)
  message(FATAL_ERROR "the solve tests need GMP's C++ interface (gmpxx.h, libgmpxx, libgmp): "
                      "apt-get install libgmp-dev")
endif()
add_library(recur_test_gmpxx INTERFACE)
target_include_directories(recur_test_gmpxx INTERFACE ${GMPXX_INCLUDE_DIR})
target_link_libraries(recur_test_gmpxx INTERFACE ${GMPXX_LIBRARY} ${GMP_LIBRARY})

recur_test(NAME recur_solve_tests
  SOURCES graph_test.cpp graph_random_test.cpp block_iteration_test.cpp interval_update_test.cpp block_schedule_test.cpp bounded_ctl_test.cpp reach_test.cpp reward_test.cpp steady_test.cpp random_test.cpp
          exact_test.cpp exact_rational.cpp rational_models.cpp exact_solve_test.cpp
  DEPS recur_solve recur_test_gmpxx)
