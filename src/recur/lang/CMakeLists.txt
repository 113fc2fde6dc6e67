recur_layer(NAME recur_lang
  SOURCES lexer.cpp ast.cpp parser.cpp expression_parser.cpp compiled_expr.cpp compile.cpp rename.cpp check.cpp
  DEPS recur_base)
