# Benchmarks: plain executables printing tables (never run by ctest).
add_executable(recur_exact_bench exact_bench.cpp)
target_link_libraries(recur_exact_bench PRIVATE recur_scenario_exact)
