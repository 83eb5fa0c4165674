# Script tests of the language: tests/lang/<feature>/<case>.geo state their expected
# output and errors in comments (see run_tests.py); one CTest test runs them all.
# Subfolders with their own CMakeLists.txt (the front end's syntax/ and ast/) are added too.
add_test(NAME lang_scripts
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_tests.py
          --bin $<TARGET_FILE:geovm> --dir ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(lang_scripts PROPERTIES TIMEOUT 600)
file(GLOB lang_suites RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(s ${lang_suites})
  get_filename_component(d ${s} DIRECTORY)
  add_subdirectory(${d})
endforeach()
