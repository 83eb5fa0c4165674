// The reader of plain parsed-view bodies (the text between the braces of
// `View "name" { ... };` when it holds only primitives with number literals, TIME and
// INTERPOLATION_SCHEME: see lang/view_body.h). It decodes the numbers straight into a
// ListData's flat arrays, sized exactly by a first counting pass.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "post/views/list_data.h"

namespace geovm::post {

// An error at byte `offset` of the body; once located, `newlines` newlines and then
// `column` bytes lie between the body's start and the error.
class TextError : public std::runtime_error {
 public:
  TextError(size_t offset, const std::string& msg) : std::runtime_error(msg), offset(offset) {}
  void locate(std::string_view body);
  size_t offset;
  size_t newlines = 0, column = 0;
};

// Called as decoding advances (with the number of bytes of the body decoded so far).
using BodyProgress = std::function<void(size_t)>;

// Adds the items of `body` to `data` (finalize() is left to the caller). Throws
// TextError on a syntax error or on an element with a wrong number of values.
void readPlainBody(std::string_view body, ListData& data, const BodyProgress& progress = {});
// The same for the body at [offset, offset + length) of file `path`, whose size must
// still be `fileSize`, read from the file mapped in memory (no copy; the pages read are
// released as reading advances). The TextError is located; a file that cannot be read
// or has changed is a std::runtime_error.
void readPlainBodyFile(const std::string& path, size_t offset, size_t length, uint64_t fileSize,
                       ListData& data);

// The same from `text`, the file's bytes already in memory (the parser's buffer, handed
// over with the compiled script; malloc'd memory): the body is read once, and the whole
// huge pages of it decoded become the room of the list being filled as the reading
// advances (common/huge_pages.h's moveHugePages: the data's pages are the text's, never
// zero-filled), or are given back; either way they read as zeros afterwards.
void readPlainBodyOnce(std::string_view text, size_t offset, size_t length, ListData& data);

}  // namespace geovm::post
