# geometry: the built-in CAD kernel (boundary representation, curves, surfaces, tags).
add_library(geometry INTERFACE)
target_link_libraries(geometry INTERFACE common Eigen3::Eigen)
