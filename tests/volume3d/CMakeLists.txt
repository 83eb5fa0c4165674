geovm_add_gtest(test_volume3d SOURCES test_tet_mesher.cpp LIBS mesh geometry)
target_include_directories(test_volume3d PRIVATE ${CMAKE_SOURCE_DIR}/tests)
geovm_add_gtest(test_tetgen_child SOURCES test_tetgen_child.cpp LIBS mesh geometry)
target_include_directories(test_tetgen_child PRIVATE ${CMAKE_SOURCE_DIR}/tests)
