recur_test(NAME recur_lp_tests SOURCES exact_vertex_test.cpp DEPS recur_lp)
