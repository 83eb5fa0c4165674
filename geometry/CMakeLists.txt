# geometry: the built-in CAD kernel (boundary representation, curves, surfaces, tags).
geovm_module(geometry DEPS common Eigen3::Eigen)
add_subdirectory(occ)
