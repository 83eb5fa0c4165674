// The number options Gmsh keeps as integers or booleans (see integer_options.cpp).
#pragma once
#include <string_view>

namespace geovm::stdlib {

// The value Gmsh stores when a script assigns x to the number option `name` (a full
// name): x truncated for the options Gmsh keeps as integers ("Mesh.Algorithm"), 0 or 1
// for its boolean options, x itself otherwise.
double storedOptionNumber(std::string_view name, double x);

}  // namespace geovm::stdlib
