# Tests of the OpenCASCADE kernel (geometry/occ) through scripts: tags after booleans,
# measures of solids, boundaries, file round trips and errors, checked against gmsh 4.8.4.
geovm_add_gtest(test_occ SOURCES test_occ.cpp LIBS lang stdlib mesh geometry geometry_occ)
geovm_add_gtest(test_occ_mesh SOURCES test_occ_mesh.cpp LIBS lang stdlib mesh geometry geometry_occ)
