# Benchmark programs, built only when asked (cmake --build build --target mesh_io_bench).
add_executable(mesh_io_bench EXCLUDE_FROM_ALL mesh_io_bench.cpp)
target_link_libraries(mesh_io_bench PRIVATE mesh)
target_include_directories(mesh_io_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# The picture renderer: a 500,000-triangle mesh to a 1600x1200 PNG (post/render).
add_executable(render_bench EXCLUDE_FROM_ALL render_bench.cpp)
target_link_libraries(render_bench PRIVATE post)
