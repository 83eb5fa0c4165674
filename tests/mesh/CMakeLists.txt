geovm_add_gtest(test_mesh SOURCES test_io.cpp test_ops.cpp test_mesher1d.cpp test_homology.cpp LIBS mesh)
target_include_directories(test_mesh PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# Homology and cohomology (mesh/homology) on small scripts: gmsh 4.8.4's ranks and
# physical groups (recorded in each script), each chain a relative cycle or cocycle,
# chains and cochains paired unimodularly.
add_test(NAME homology_scripts
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_homology.py $<TARGET_FILE:geovm>
          ${CMAKE_CURRENT_SOURCE_DIR}/homology)
set_tests_properties(homology_scripts PROPERTIES TIMEOUT 600)
