# The script tests: every tests/lang/<feature>/<case>.geo states its expected output,
# errors or golden dump in comments, and tests/lang/test.py runs each one in a fresh
# temporary copy of its folder. lang_scripts_runner tests the runner itself.
add_test(NAME lang_scripts
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/lang/test.py
          --bin $<TARGET_FILE:geovm> --dir ${CMAKE_SOURCE_DIR}/tests/lang)
set_tests_properties(lang_scripts PROPERTIES TIMEOUT ${GEOVM_SCRIPT_TIMEOUT})
add_test(NAME lang_scripts_runner
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_script_runner.sh
          ${CMAKE_SOURCE_DIR}/tests/lang/test.py $<TARGET_FILE:geovm>)
geovm_add_gtest(test_runner SOURCES test_runner.cpp LIBS lang stdlib)
