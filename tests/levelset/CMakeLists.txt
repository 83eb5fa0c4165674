# Tests of the level sets and of the mesh cut along them (mesh/levelset/,
# stdlib/levelset_natives.cpp): function values, a cut compared with Gmsh 4.8's own
# output, and scripts run on a session.
geovm_add_gtest(test_levelset SOURCES test_levelset.cpp LIBS lang stdlib mesh geometry)
target_include_directories(test_levelset PRIVATE ${CMAKE_SOURCE_DIR}/tests)
