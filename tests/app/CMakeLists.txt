geovm_add_gtest(test_app SOURCES test_cli.cpp test_driver.cpp LIBS app)
target_include_directories(test_app PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# Every flag of gmsh 4.8.4's -help, accepted or refused with the documented error.
add_test(NAME gmsh_flags
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_gmsh_flags.py $<TARGET_FILE:geovm>)
set_tests_properties(gmsh_flags PROPERTIES TIMEOUT 600)
# The log's skeleton in gmsh's order on t1, t2, t3 (gmsh run by the test), and lines
# reaching a pipe as they are printed.
add_test(NAME log_lines
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_log_lines.py $<TARGET_FILE:geovm>
          ${GEOVM_SHARED_DIR}/conformance/corpus/tutorials)
set_tests_properties(log_lines PROPERTIES TIMEOUT 600)
# -0 / .geo_unrolled: byte-identical to gmsh 4.8.4's files on small models, and every
# tutorial written at -0 read back by geovm and by gmsh (run by the test) with the same
# entities and physical groups.
add_test(NAME geo_unrolled
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_geo_unrolled.py $<TARGET_FILE:geovm>
          ${GEOVM_SHARED_DIR}/conformance/corpus/tutorials)
set_tests_properties(geo_unrolled PROPERTIES TIMEOUT 600)
# The mesh readers' log lines (N entities / nodes / elements, STL solids) as gmsh 4.8.4's.
add_test(NAME reader_log
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reader_log.py $<TARGET_FILE:geovm>)
# -barycentric_refine and -check against gmsh 4.8.4's files and log lines.
add_test(NAME batch_modes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_batch_modes.py $<TARGET_FILE:geovm>)
