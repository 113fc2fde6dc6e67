# Warnings are errors in every configuration: a warning that is allowed to stay is one nobody reads.
add_compile_options(-Wall -Wextra -Werror -Wshadow -Wno-unused-parameter)
