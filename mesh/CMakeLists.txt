# mesh: the mesh data model, exact predicates, the 1D/2D/3D meshers, size fields and mesh file formats.
geovm_module(mesh DEPS common geometry ${TETGEN_LIBRARY})
