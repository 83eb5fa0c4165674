# mesh: the mesh data model, the 1D/2D/3D meshers, size fields and mesh file formats.
add_library(mesh INTERFACE)
target_link_libraries(mesh INTERFACE common geometry)
