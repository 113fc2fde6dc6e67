add_subdirectory(recur)
add_subdirectory(cli)
