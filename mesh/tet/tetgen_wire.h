// The bytes exchanged with a TetGen child process (tetgen_child.h): one frame (kind, code,
// length, then the bytes) from the child, and TetGen's input and output packed as raw
// arrays. Shared by the forked child and the geovm-tetgen helper (helper/), which links
// this file and TetGen only.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class tetgenio;

namespace geovm::mesh::tetwire {

// The frame's header; `kind` is ChildOutcome::Kind.
struct FrameHeader {
  int32_t kind, code;
  uint64_t size;
};

// Writes all of [p, p+n) to fd; false when the pipe failed.
bool writeAll(int fd, const void* p, size_t n);
// Reads exactly n bytes from fd into p; false at its end or on an error before.
bool readExact(int fd, void* p, size_t n);
// Appends everything readable from fd until its end to `out`.
void readAll(int fd, std::vector<char>& out);

// Runs `work` and writes its frame to fd: Ok with its bytes, ThrewInt with the int it
// threw (TetGen's error code), Threw with an exception's text. False when fd failed.
bool runAndSendFrame(int fd, const std::function<std::vector<char>()>& work);

// TetGen's switches and the parts of its input geovm fills (points, point sizes, facets
// of polygons, facet markers, holes, regions); unpackInput throws on truncated bytes.
std::vector<char> packInput(const std::string& switches, const tetgenio& in);
void unpackInput(const std::vector<char>& bytes, std::string& switches, tetgenio& in);

// What the callers read from TetGen's output: points, point sizes, tetrahedra, neighbours.
std::vector<char> packOutput(const tetgenio& out);
void unpackOutput(const std::vector<char>& bytes, tetgenio& out);

}  // namespace geovm::mesh::tetwire
