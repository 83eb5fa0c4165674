# Recombination into quadrangles, element quality, element order and refinement.
geovm_add_gtest(test_quads
  SOURCES test_quality.cpp test_matching.cpp test_recombine.cpp test_commands.cpp
  LIBS mesh geometry)
target_include_directories(test_quads PRIVATE ${CMAKE_SOURCE_DIR}/tests)
