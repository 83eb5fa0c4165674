# Tests: every subfolder with a CMakeLists.txt is a test suite (GoogleTest binaries and
# script-driven tests), registered with CTest.

# Time limit of the tests that run geovm on many scripts; the sanitizer build runs several
# times slower.
set(GEOVM_SCRIPT_TIMEOUT 600)
set(GEOVM_LONG_SCRIPT_TIMEOUT 900)  # the downstream tutorial files (meshed to 3D, order 2)
if(GEOVM_SANITIZE)
  set(GEOVM_SCRIPT_TIMEOUT 2400)
  set(GEOVM_LONG_SCRIPT_TIMEOUT 3600)
endif()

# geovm_add_gtest(NAME SOURCES... LIBS libs...): a GoogleTest binary registered with CTest.
function(geovm_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GEOVM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GEOVM_SHARED_DIR="${GEOVM_SHARED_DIR}"
    GEOVM_BIN="$<TARGET_FILE:geovm>")
  add_dependencies(${name} geovm)
  # A GTEST_SKIP() shows as skipped in CTest (not passed); ./test fails on it under CI=true.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30
    PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

file(GLOB suites RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT suites)
foreach(s ${suites})
  get_filename_component(d ${s} DIRECTORY)
  add_subdirectory(${d})
endforeach()
