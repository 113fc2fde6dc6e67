# Warnings are errors in every configuration: a warning that is allowed to stay is one nobody reads.
add_compile_options(-Wall -Wextra -Werror -Wshadow -Wno-unused-parameter)
# GCC 12 reports std::string operations inlined at -O3 as overlapping copies (GCC bug 105329,
# a false positive in libstdc++'s own code); the check stays on for clang.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
