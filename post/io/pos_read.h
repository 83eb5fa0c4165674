// Reading Gmsh's POS 1.x list format ($PostFormat 1.0 to 1.4, ASCII or binary,
// one or more $View sections), as Save View writes it with PostProcessing.Format 0/1.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "post/views/list_data.h"

namespace geovm::post {

// True when `text` starts (after blanks) with "$PostFormat" or "$View".
bool isPos1File(std::string_view text);
// The views of the file (finalized); throws ScriptError naming the file and the line
// (ASCII) or byte offset (binary) on malformed data.
std::vector<std::shared_ptr<ListData>> readPos1(const std::string& path, std::string_view text);

}  // namespace geovm::post
