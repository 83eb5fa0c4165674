# Front-end tests: lexer and parser unit tests, the whole conformance corpus must parse,
# broken scripts (tests/lang/syntax) must be rejected at the stated line and column, and
# -dump_ast golden files (tests/lang/ast).
geovm_add_gtest(test_lang
  SOURCES test_lexer.cpp test_parser.cpp test_corpus.cpp test_syntax_errors.cpp test_ast_golden.cpp
  LIBS lang)
target_include_directories(test_lang PRIVATE ${CMAKE_SOURCE_DIR}/tests)
