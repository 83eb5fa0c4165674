// The STL reader (ASCII and binary): each solid becomes a discrete surface with the
// next free tag; coincident vertices (within Geometry.Tolerance of the bounding box)
// are merged into shared nodes.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>

#include "mesh/io/io_common.h"
#include "mesh/mesh_ops.h"

namespace geovm::mesh {
namespace {

struct Solid {
  std::vector<double> xyz;  // 9 per triangle
  std::string name;         // as Gmsh names it: printable characters only
};

// Gmsh's name of a solid: the text after "solid " (ASCII) or the header (binary),
// without the characters outside ' '..'~'.
std::string solidName(std::string_view raw) {
  std::string name;
  for (char c : raw.substr(0, raw.find('\0')))
    if (c >= 32 && c <= 126) name += c;
  return name;
}

// ASCII STL; throws with the line of the first unexpected token.
std::vector<Solid> parseAscii(const std::string& path, std::string_view t) {
  std::vector<Solid> solids;
  size_t pos = 0, last = 0;  // last: where the last word started
  auto word = [&]() {
    while (pos < t.size() && std::isspace((unsigned char)t[pos])) pos++;
    size_t b = last = pos;
    while (pos < t.size() && !std::isspace((unsigned char)t[pos])) pos++;
    return t.substr(b, pos - b);
  };
  auto fail = [&](const std::string& what) { throw ScriptError(io::locOf(path, t, last), what); };
  auto skipLine = [&]() {
    size_t e = t.find('\n', pos);
    pos = e == std::string_view::npos ? t.size() : e + 1;
  };
  auto real = [&]() {
    std::string_view w = word();
    double v = 0;
    auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size())
      fail(fmt::format("expected a vertex coordinate, found '{}'", w));
    return v;
  };
  for (;;) {
    std::string_view w = word();
    if (w.empty()) break;
    if (w != "solid") fail(fmt::format("expected 'solid', found '{}'", w));
    size_t lineEnd = std::min(t.find('\n', last), t.size());
    solids.emplace_back();
    if (lineEnd > last + 6) solids.back().name = solidName(t.substr(last + 6, lineEnd - last - 6));
    skipLine();
    for (;;) {
      w = word();
      if (w == "endsolid") {
        skipLine();
        break;
      }
      if (w != "facet")
        fail(fmt::format("expected 'facet' or 'endsolid', found '{}'",
                         w.empty() ? "end of file" : w));
      skipLine();  // normal: recomputed from the vertices
      if (word() != "outer" || word() != "loop") fail("expected 'outer loop'");
      for (int v = 0; v < 3; v++) {
        if (word() != "vertex") fail("expected 'vertex'");
        for (int c = 0; c < 3; c++) solids.back().xyz.push_back(real());
      }
      if (word() != "endloop") fail("expected 'endloop' (only triangles are supported)");
      if (word() != "endfacet") fail("expected 'endfacet'");
    }
  }
  return solids;
}

std::vector<Solid> parseBinary(const std::string& path, std::string_view t) {
  if (t.size() < 84) throw ScriptError(fmt::format("'{}': not an STL file (too short)", path));
  uint32_t n;
  std::memcpy(&n, t.data() + 80, 4);
  if (t.size() < 84 + size_t(n) * 50)
    throw ScriptError(
        fmt::format("'{}': binary STL announces {} triangles but is truncated", path, n));
  Solid s;
  s.name = solidName(t.substr(0, 80));
  s.xyz.reserve(size_t(n) * 9);
  for (size_t i = 0; i < n; i++) {
    float rec[12];
    std::memcpy(rec, t.data() + 84 + i * 50, sizeof rec);
    for (int k = 3; k < 12; k++) s.xyz.push_back(rec[k]);
  }
  return {std::move(s)};
}

bool looksAscii(std::string_view t) {
  if (t.substr(0, 5) != "solid") return false;
  std::string_view head = t.substr(0, 2048);
  if (head.find("facet") != std::string_view::npos ||
      head.find("endsolid") != std::string_view::npos)
    return true;
  if (t.size() >= 84) {
    uint32_t n;
    std::memcpy(&n, t.data() + 80, 4);
    return t.size() != 84 + size_t(n) * 50;
  }
  return true;
}

}  // namespace

void readStl(Mesh& mesh, const std::string& path, const ReadInfo& info) {
  io::MappedFile file(path);
  std::string_view text = file.text();
  const bool ascii = looksAscii(text);
  if (!ascii && info) info("Mesh is in binary format");
  std::vector<Solid> solids = ascii ? parseAscii(path, text) : parseBinary(path, text);
  for (size_t i = 0; info && i < solids.size(); i++)
    info(fmt::format("{} facets in solid {} {}", solids[i].xyz.size() / 9, i, solids[i].name));
  std::vector<double> all;
  for (const Solid& s : solids) all.insert(all.end(), s.xyz.begin(), s.xyz.end());
  BBox box;
  for (size_t i = 0; i < all.size(); i += 3) box.add(&all[i]);
  double diag = 0;
  for (int c = 0; c < 3; c++) diag += (box.max[c] - box.min[c]) * (box.max[c] - box.min[c]);
  std::vector<size_t> rep = mergeClosePoints(all, 1e-8 * (diag > 0 ? std::sqrt(diag) : 1.0));
  Tag nextNode = mesh.maxNodeTag() + 1, nextElem = mesh.maxElementTag() + 1;
  int nextSurface = 1;
  for (const MeshEntity& e : mesh.entities())
    if (e.dim == 2) nextSurface = std::max(nextSurface, e.tag + 1);
  std::vector<Tag> nodeOf(rep.size(), 0);
  size_t base = 0;
  for (const Solid& s : solids) {
    MeshEntity& e = mesh.entity(2, nextSurface++);
    e.discrete = true;
    ElementBlock& b = e.block(2);
    const size_t nv = s.xyz.size() / 3;
    for (size_t v = 0; v < nv; v++) {
      size_t g = base + v, r = rep[g];
      if (!nodeOf[r]) {
        nodeOf[r] = nextNode++;
        e.addNode(nodeOf[r], all[3 * r], all[3 * r + 1], all[3 * r + 2]);
      }
      b.nodes.push_back(nodeOf[r]);
      if (v % 3 == 2) b.tags.push_back(nextElem++);
    }
    base += nv;
  }
  mesh.updateBoundingBoxes();
}

}  // namespace geovm::mesh
