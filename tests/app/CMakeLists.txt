geovm_add_gtest(test_app SOURCES test_cli.cpp test_driver.cpp LIBS app)
target_include_directories(test_app PRIVATE ${CMAKE_SOURCE_DIR}/tests)
