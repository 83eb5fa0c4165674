// Writers of list-based views: the parsed format (`View "name" { ST(..){..}; };`, the
// format Gmsh writes for .pos files by default) and Gmsh's 1.3 POS format, ASCII or
// binary ($PostFormat / $View). Text goes through common/atomic_file.h.
#pragma once
#include <string>

#include "post/views/list_data.h"

namespace geovm::post {

enum class PosFormat { Parsed, Ascii13, Binary13 };

// Writes `data` to `path` (appending when `append`). Returns an empty string or the
// error; a view with an interpolation scheme cannot be written in these formats.
std::string writePos(const ListData& data, const std::string& path, PosFormat format, bool append);

// The parsed-format text of a view.
std::string parsedText(const ListData& data);

}  // namespace geovm::post
