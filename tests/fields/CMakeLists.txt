# Mesh size fields: each field type's value at chosen points against its formula, the
# MathEval expression compiler, option checking, and meshing with fields end to end.
geovm_add_gtest(test_fields SOURCES test_field_values.cpp test_field_expr.cpp test_field_mesh.cpp LIBS mesh)
target_include_directories(test_fields PRIVATE ${CMAKE_SOURCE_DIR}/tests)
