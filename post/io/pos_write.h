// Writers of list-based views: the parsed format (`View "name" { ST(..){..}; };`, the
// format Gmsh writes for .pos files by default) and Gmsh's 1.3 POS format, ASCII or
// binary ($PostFormat / $View), STL of its surface elements and Gmsh's text format.
// Text goes through common/atomic_file.h.
#pragma once
#include <string>

#include "post/views/list_data.h"

namespace geovm::post {

enum class PosFormat { Parsed, Ascii13, Binary13 };

// Writes `data` to `path` (appending when `append`). Returns an empty string or the
// error; a view with an interpolation scheme cannot be written in these formats.
std::string writePos(const ListData& data, const std::string& path, PosFormat format, bool append);

// Gmsh's STL of a view: its triangles and quadrangles (2 facets each) at their first
// coordinates, facet normals from their first 3 nodes. Error text when it has none.
std::string writeStl(const ListData& data, const std::string& path);
// Gmsh's text format: a line per step and element, "step time 0 element x y z values"
// for each node (%.16g).
std::string writeTxt(const ListData& data, const std::string& path);

// The parsed-format text of a view.
std::string parsedText(const ListData& data);

}  // namespace geovm::post
