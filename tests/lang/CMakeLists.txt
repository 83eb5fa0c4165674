# Front-end tests: lexer and parser unit tests, and the whole conformance corpus must
# parse. The scripts of tests/lang/<feature>/ (syntax errors and -dump_ast golden files
# included) are run by tests/lang/test.py, registered in tests/lang_scripts/.
geovm_add_gtest(test_lang
  SOURCES test_lexer.cpp test_parser.cpp test_corpus.cpp
  LIBS lang)
target_include_directories(test_lang PRIVATE ${CMAKE_SOURCE_DIR}/tests)
