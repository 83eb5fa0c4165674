# mesh: the mesh data model and the drivers (this folder), with the meshers, size fields
# and file formats in the subfolders (each has a README saying what it holds).
set(mesh_subdirs io tri2d tet delaunay3d structured quad fields boundary_layer levelset partition
  homology)
set(mesh_sub_srcs)
foreach(sub ${mesh_subdirs})
  file(GLOB s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/*.cpp)
  list(APPEND mesh_sub_srcs ${s})
endforeach()
# LEMON 1.3.1 (liblemon-dev) does not compile as C++20 (std::allocator::construct): the
# one file that includes it is C++17.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/quad/perfect_matching.cpp
  PROPERTIES COMPILE_OPTIONS "-std=c++17")
# The quality measures as vector instructions: no errno to set (every square root's
# argument is a sum of squares) and no trap to keep (a quotient by 0 is discarded); the
# values are the same bits.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/quality.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
geovm_module(mesh DEPS common geometry ${TETGEN_LIBRARY} ${METIS_LIBRARY} SOURCES ${mesh_sub_srcs})
# geovm-tetgen: the helper process TetGen runs in (tet/tetgen_child.cpp starts it with
# posix_spawn, no fork of geovm's address space), beside the executables, installed in
# lib/geovm. It links TetGen alone; every user of mesh builds it.
add_executable(geovm-tetgen tet/helper/tetgen_helper.cpp tet/tetgen_wire.cpp)
target_include_directories(geovm-tetgen PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(geovm-tetgen PRIVATE ${TETGEN_LIBRARY})
install(TARGETS geovm-tetgen RUNTIME DESTINATION lib/geovm)
add_dependencies(mesh geovm-tetgen)
