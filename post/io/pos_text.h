// The reader of plain parsed-view bodies (the text between the braces of
// `View "name" { ... };` when it holds only primitives with number literals, TIME and
// INTERPOLATION_SCHEME: see lang/view_body.h). It decodes the numbers straight into a
// ListData's flat arrays, sized exactly by a first counting pass.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string_view>

#include "post/views/list_data.h"

namespace geovm::post {

// An error at byte `offset` of the body.
class TextError : public std::runtime_error {
 public:
  TextError(size_t offset, const std::string& msg) : std::runtime_error(msg), offset(offset) {}
  size_t offset;
};

// Adds the items of `body` to `data` (finalize() is left to the caller). Throws
// TextError on a syntax error or on an element with a wrong number of values.
void readPlainBody(std::string_view body, ListData& data);

}  // namespace geovm::post
