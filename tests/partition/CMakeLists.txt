# Mesh partitioning (issue 24): geovm's partitioned files checked against gmsh 4.8.4's own
# -part and read by gmsh's Python API and meshio (Debian's python3-gmsh, python3-meshio).
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME partition_files
    COMMAND ${DEBIAN_PYTHON3} -W ignore ${CMAKE_CURRENT_SOURCE_DIR}/check_partition.py $<TARGET_FILE:geovm>)
  set_tests_properties(partition_files PROPERTIES TIMEOUT ${GEOVM_SCRIPT_TIMEOUT})
else()
  message(WARNING "No /usr/bin/python3: the partition file tests are not registered")
endif()
