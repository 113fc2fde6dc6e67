recur_test(NAME recur_lang_tests
  SOURCES lang_test_util.cpp lexer_test.cpp parser_test.cpp expression_test.cpp check_test.cpp
  DEPS recur_lang)
