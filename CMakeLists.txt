# geovm: a Gmsh-compatible mesh generator running .geo/.pos scripts on a bytecode VM.
# Top-level build: one library per folder, the geovm executable in build/bin, tests under tests/.
cmake_minimum_required(VERSION 3.20)
project(geovm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The Gmsh version geovm reports to scripts (GMSH_MAJOR_VERSION etc.) and -version.
set(GEOVM_GMSH_VERSION "4.12.0")

# The project's own targets build warning-free: -Werror (GEOVM_WERROR=OFF for a newer
# compiler's new warnings until they are fixed).
option(GEOVM_WERROR "Treat compiler warnings as errors" ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wno-unused-parameter)
  # GCC 12's -Wrestrict reports std::string concatenations falsely (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-restrict)
  endif()
  if(GEOVM_WERROR)
    add_compile_options(-Werror)
  endif()
endif()

# GEOVM_SANITIZE=address,undefined: build everything with those sanitizers (`./test
# --sanitize` does it in build-asan/).
set(GEOVM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
if(GEOVM_SANITIZE)
  add_compile_options(-fsanitize=${GEOVM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # gcc 12's flow warnings are unreliable on sanitized code (the instrumentation hides
  # what the optimiser proves): LEMON's ArrayMap reported maybe-uninitialized, std::sort
  # on a one-element range array-bounds. They stay warnings here; the release build,
  # where they are exact, keeps them errors.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-error=maybe-uninitialized -Wno-error=array-bounds
                        -Wno-error=stringop-overflow -Wno-error=stringop-overread)
  endif()
  add_link_options(-fsanitize=${GEOVM_SANITIZE})
endif()

# GEOVM_FUZZ: the libFuzzer targets in fuzz/ (clang only; fuzz/README.md). Every library
# is instrumented for libFuzzer with ASan and UBSan; off by default, not part of ./test.
option(GEOVM_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(GEOVM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GEOVM_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# GEOVM_CHECK_FORMAT: register the clang-format check (scripts/check-format) with CTest.
option(GEOVM_CHECK_FORMAT "Check with CTest that every C++ file is clang-formatted" ON)

# Dependencies: Debian packages only (scripts/install-deps installs them).
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_program(RE2C_EXECUTABLE re2c REQUIRED)
find_program(LEMON_EXECUTABLE lemon REQUIRED)
find_file(LEMON_TEMPLATE lempar.c PATHS /usr/share/lemon /usr/local/share/lemon /usr/share/sqlite3 REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h PATHS /usr/include /usr/include/tetgen REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
# LEMON, the graph library (liblemon-dev, header-only here: its weighted perfect matching
# recombines triangles, mesh/quad). Its headers are in /usr/include: checked, not added.
find_path(LEMON_GRAPH_INCLUDE_DIR lemon/matching.h REQUIRED)
# METIS 5.1 (libmetis-dev): the graph partitioner behind -part and PartitionMesh
# (mesh/partition). A missing header or library stops the configuration with the package.
find_path(METIS_INCLUDE_DIR metis.h PATHS /usr/include /usr/include/metis)
find_library(METIS_LIBRARY NAMES metis)
if(NOT METIS_INCLUDE_DIR OR NOT METIS_LIBRARY)
  message(FATAL_ERROR "METIS not found (metis.h and libmetis): install Debian's libmetis-dev "
                      "(scripts/install-deps does)")
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
# Cairo (libcairo2-dev): the picture renderer's PNG, SVG, PDF and EPS surfaces (post/render).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# libjpeg (libjpeg-dev, libjpeg-turbo): JPEG pictures (`Print "x.jpg";`, post/render).
find_package(JPEG REQUIRED)

# Material beside the project (spec, conformance corpus, benchmarks).
# The environment variable GEOVM_SHARED_DIR overrides the default place (for checkouts
# that are not beside shared/).
if(DEFINED ENV{GEOVM_SHARED_DIR})
  set(shared_default "$ENV{GEOVM_SHARED_DIR}")
else()
  set(shared_default "${CMAKE_SOURCE_DIR}/../shared")
endif()
set(GEOVM_SHARED_DIR "${shared_default}" CACHE PATH "The shared/ folder beside the project")
if(NOT EXISTS "${GEOVM_SHARED_DIR}/conformance/run.py")
  message(FATAL_ERROR "No ${GEOVM_SHARED_DIR}/conformance/run.py: geovm's build and tests need "
    "the shared/ folder (spec, conformance corpus) beside the project; give its place with "
    "-DGEOVM_SHARED_DIR=PATH or the environment variable GEOVM_SHARED_DIR.")
endif()

# geovm_module(NAME DEPS libs...): the library of one folder, made of every .cpp/.c in
# it (an interface library while the folder has no source yet).
function(geovm_module name)
  cmake_parse_arguments(M "" "" "DEPS;SOURCES" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
  list(APPEND srcs ${M_SOURCES})
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(${name} PUBLIC ${M_DEPS})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(${name} INTERFACE ${M_DEPS})
  endif()
endfunction()

add_subdirectory(common)
add_subdirectory(geometry)
add_subdirectory(mesh)
add_subdirectory(post)
add_subdirectory(vm)
add_subdirectory(stdlib)
add_subdirectory(lang)
add_subdirectory(repl)
add_subdirectory(app)
add_subdirectory(bench)  # benchmark programs, built only when asked
if(GEOVM_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(tests)
