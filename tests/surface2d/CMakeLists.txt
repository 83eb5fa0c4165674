geovm_add_gtest(test_surface2d SOURCES test_curved_surfaces.cpp test_embedded.cpp test_compound.cpp test_boundary_layer.cpp test_thin_parts.cpp LIBS mesh geometry)
target_include_directories(test_surface2d PRIVATE ${CMAKE_SOURCE_DIR}/tests)
