# The recur executable. Command files join as their layers land.
add_executable(recur main.cpp)
target_link_libraries(recur PRIVATE recur_base)
