# Benchmark programs, built only when asked (cmake --build build --target mesh_io_bench).
add_executable(mesh_io_bench EXCLUDE_FROM_ALL mesh_io_bench.cpp)
target_link_libraries(mesh_io_bench PRIVATE mesh)
target_include_directories(mesh_io_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
