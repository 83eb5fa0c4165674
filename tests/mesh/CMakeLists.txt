geovm_add_gtest(test_mesh SOURCES test_io.cpp test_ops.cpp test_mesher1d.cpp LIBS mesh)
target_include_directories(test_mesh PRIVATE ${CMAKE_SOURCE_DIR}/tests)
