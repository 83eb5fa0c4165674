# Downstream readers of our mesh files (meshio, VTK, Gmsh's Python API), run by Debian's
# own Python, where python3-meshio, python3-vtk9 and python3-gmsh install their modules.
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME downstream_solver_files
    COMMAND ${DEBIAN_PYTHON3} -W ignore ${CMAKE_CURRENT_SOURCE_DIR}/check_solver_files.py $<TARGET_FILE:geovm>)
  set_tests_properties(downstream_solver_files PROPERTIES TIMEOUT ${GEOVM_SCRIPT_TIMEOUT})
  # Issue 16's done-when on the tutorials t1, t2, t3, t11 and the examples.
  add_test(NAME downstream_tutorial_files
    COMMAND ${DEBIAN_PYTHON3} -W ignore ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial_files.py
      $<TARGET_FILE:geovm> ${GEOVM_SHARED_DIR}/conformance/corpus/tutorials ${CMAKE_SOURCE_DIR}/examples)
  set_tests_properties(downstream_tutorial_files PROPERTIES TIMEOUT ${GEOVM_LONG_SCRIPT_TIMEOUT})
else()
  message(WARNING "No /usr/bin/python3: the downstream file tests are not registered")
endif()
