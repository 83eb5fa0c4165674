# The 2D triangulation kernel: exact predicates, Delaunay, constrained Delaunay, refinement.
geovm_add_gtest(test_delaunay
  SOURCES test_predicates.cpp test_delaunay2d.cpp test_cdt.cpp test_refine.cpp test_adapt.cpp
  LIBS mesh)
target_include_directories(test_delaunay PRIVATE ${CMAKE_SOURCE_DIR}/tests)

# The kernel's benchmark (not built by default): cmake --build build --target bench_tri2d
add_executable(bench_tri2d EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/bench/tri2d_bench.cpp)
target_link_libraries(bench_tri2d PRIVATE mesh)
