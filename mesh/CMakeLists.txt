# mesh: the mesh data model, exact predicates, the 1D/2D/3D meshers, size fields and mesh file formats.
# delaunay3d/: our 3D Delaunay refinement kernel (its README says what it does).
file(GLOB delaunay3d_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/delaunay3d/*.cpp)
geovm_module(mesh DEPS common geometry ${TETGEN_LIBRARY} SOURCES ${delaunay3d_srcs})
