# The conformance ratchet: every file listed in passing.txt must keep passing the
# shared harness (Gmsh's tutorials, examples and benchmarks compared with Gmsh's results).
# The top-level CMakeLists.txt stops configuring when run.py is missing: the ratchet
# never disappears silently.
set(runner ${GEOVM_SHARED_DIR}/conformance/run.py)
add_test(NAME conformance_ratchet
  COMMAND ${Python3_EXECUTABLE} ${runner} --bin $<TARGET_FILE:geovm>
          --list ${CMAKE_CURRENT_SOURCE_DIR}/passing.txt -q --timeout 120)
set_tests_properties(conformance_ratchet PROPERTIES TIMEOUT 1800)
