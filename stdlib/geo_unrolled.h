// The model written as a .geo script, Gmsh's ".geo_unrolled" (stdlib/geo_unrolled.cpp):
// what `-0`, `-o x.geo_unrolled` and `Save "x.geo_unrolled"` write.
#pragma once
#include <string>

#include "stdlib/session.h"

namespace geovm::stdlib {

// The script, as Gmsh 4.8.4's GModel::writeGEO writes it ("Skipping surface" errors go to
// `log`), both kernels' entities.
std::string geoUnrolledText(const Session& s, Log& log);
// Writes it to `path` (atomically). Throws ScriptError when it cannot.
void writeGeoUnrolled(const Session& s, const std::string& path, Log& log);

}  // namespace geovm::stdlib
