geovm_add_gtest(test_structured SOURCES test_transfinite.cpp test_extrude.cpp test_boundary_layer.cpp test_transfinite_volume.cpp LIBS mesh geometry)
target_include_directories(test_structured PRIVATE ${CMAKE_SOURCE_DIR}/tests)
