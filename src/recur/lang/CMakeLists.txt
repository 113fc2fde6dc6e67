recur_layer(NAME recur_lang
  SOURCES lexer.cpp ast.cpp parser.cpp expression_parser.cpp compiled_expr.cpp compiled_expr_exact.cpp compile.cpp rename.cpp check.cpp
  DEPS recur_base)
