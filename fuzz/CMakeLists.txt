# libFuzzer targets (GEOVM_FUZZ=ON, clang only; see fuzz/README.md): every library is
# then built with -fsanitize=fuzzer-no-link,address,undefined by the top CMakeLists.txt.
foreach(target fuzz_script fuzz_mesh_readers fuzz_views)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_script PRIVATE lang stdlib)
target_link_libraries(fuzz_mesh_readers PRIVATE mesh)
target_link_libraries(fuzz_views PRIVATE lang stdlib)
