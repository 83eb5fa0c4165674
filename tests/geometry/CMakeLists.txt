geovm_add_gtest(test_geometry SOURCES test_curves.cpp test_surfaces.cpp test_model.cpp test_commands.cpp test_tagmap.cpp test_stale_points.cpp test_kernel.cpp test_entity_tables.cpp LIBS geometry)
