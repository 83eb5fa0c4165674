geovm_add_gtest(test_integration SOURCES test_model_sync.cpp test_merge_mesh.cpp test_surface_mesher.cpp test_mesh_numbering.cpp LIBS mesh geometry)
target_include_directories(test_integration PRIVATE ${CMAKE_SOURCE_DIR}/tests)
