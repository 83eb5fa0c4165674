# Tests of the project's scripts and checks of the tree: scripts/install-deps on a
# simulated machine, the include-layering rules (the checker's own test, then the tree),
# no function over 150 lines outside the VM's dispatch loop (the checker's test, then the
# tree), and, with GEOVM_CHECK_FORMAT=ON, clang-format on every C++ file.
add_test(NAME install_deps
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install_deps.sh ${CMAKE_SOURCE_DIR})
add_test(NAME check_layering_self
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_check_layering.sh ${CMAKE_SOURCE_DIR})
add_test(NAME check_layering
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-layering ${CMAKE_SOURCE_DIR})
add_test(NAME long_functions_self
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_long_functions.sh ${CMAKE_SOURCE_DIR})
add_test(NAME long_functions
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/long-functions --check)
if(GEOVM_CHECK_FORMAT)
  add_test(NAME check_format COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check-format)
endif()
add_test(NAME readme_tables
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.py
          ${CMAKE_SOURCE_DIR}/README.md $<TARGET_FILE:geovm>)
