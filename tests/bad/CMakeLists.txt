# Broken and hostile inputs (issue 22): each case states the error geovm must report
# (file, line, column, message) and exits with status 1, without crashing; the mesh
# files beside the msh/ cases are read by their Merge. Run by tests/lang/test.py.
# Sanitizer builds (GEOVM_SANITIZE) leave out the -max_memory cases: the budget is not
# enforced there (common/memory_limit.h: ASan's shadow needs terabytes of address space).
set(sanitized_args)
set(unlimited_args)
if(GEOVM_SANITIZE)
  set(sanitized_args --sanitized)
  set(unlimited_args --exclude "^limits/max_memory")
endif()
add_test(NAME bad_inputs
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/lang/test.py
          --bin $<TARGET_FILE:geovm> --dir ${CMAKE_CURRENT_SOURCE_DIR} ${unlimited_args})
set_tests_properties(bad_inputs PROPERTIES TIMEOUT ${GEOVM_SCRIPT_TIMEOUT})
# Faults: huge garbage files given as scripts (refused at once, without being read into
# memory), outputs that cannot be written (refused before any work), a full disk.
add_test(NAME faults
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/faults.py --bin $<TARGET_FILE:geovm>
          ${sanitized_args})
set_tests_properties(faults PROPERTIES TIMEOUT 240)
# SIGINT/SIGTERM stop a runaway script; a killed geovm leaves no TetGen child running.
add_test(NAME signals
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/signals.py --bin $<TARGET_FILE:geovm>)
set_tests_properties(signals PROPERTIES TIMEOUT 300)
