# Benchmarks: plain executables printing tables (never run by ctest).
add_executable(recur_exact_bench exact_bench.cpp)
target_link_libraries(recur_exact_bench PRIVATE recur_scenario_exact)

add_executable(recur_engine_bench engine_bench.cpp)
target_link_libraries(recur_engine_bench PRIVATE recur_logic benchmark::benchmark)
target_compile_definitions(recur_engine_bench PRIVATE RECUR_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(recur_bound_bench bound_bench.cpp)
target_link_libraries(recur_bound_bench PRIVATE recur_plan recur_scenario)

add_executable(recur_time_expanded_bench time_expanded_bench.cpp)
target_link_libraries(recur_time_expanded_bench PRIVATE recur_plan recur_scenario)
