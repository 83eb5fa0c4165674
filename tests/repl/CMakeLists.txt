geovm_add_gtest(test_repl SOURCES test_repl.cpp LIBS repl util)
target_include_directories(test_repl PRIVATE ${CMAKE_SOURCE_DIR}/tests)
