# The script tests of the language: every tests/lang/<feature>/<case>.geo states its
# expected output and errors in comments; tests/lang/run_tests.py checks them all (the
# front end's own tests in tests/lang/syntax and tests/lang/ast are registered by
# tests/lang/CMakeLists.txt and skipped by the runner).
add_test(NAME lang_scripts
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/lang/run_tests.py
          --bin $<TARGET_FILE:geovm> --dir ${CMAKE_SOURCE_DIR}/tests/lang)
set_tests_properties(lang_scripts PROPERTIES TIMEOUT 600)
