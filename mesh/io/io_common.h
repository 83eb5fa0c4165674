// Internal helpers shared by the mesh file writers and readers: a buffered output that
// formats numbers with std::to_chars into a large buffer flushed to an AtomicFile,
// the selection of what is saved (Gmsh's physical-group rule), and file loading.
#pragma once
#include <charconv>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "common/atomic_file.h"
#include "common/source_loc.h"
#include "mesh/element_types.h"
#include "mesh/io/mesh_io.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh::io {

// Buffered writer on an open AtomicFile: text through to_chars, binary through memcpy.
class Out {
 public:
  explicit Out(AtomicFile& f) : file_(f) { buf_.reserve(kChunk + 4096); }
  void put(std::string_view s) {
    buf_.append(s);
    check();
  }
  void put(char c) { buf_.push_back(c); }
  // An unsigned or signed integer in decimal.
  template <class I>
  void num(I v) {
    char tmp[24];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr - tmp);
  }
  // A double as printf("%.16g").
  void real(double v) {
    char tmp[32];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 16);
    buf_.append(tmp, r.ptr - tmp);
  }
  // A double as printf("%.<prec>g") or ("%.<prec>e") when `sci`.
  void real(double v, int prec, bool sci = false) {
    char tmp[40];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v,
                           sci ? std::chars_format::scientific : std::chars_format::general, prec);
    buf_.append(tmp, r.ptr - tmp);
  }
  void raw(const void* p, size_t n) {
    if (n == 0) return;
    if (n >= kChunk) {  // large arrays go straight to the file
      flush();
      file_.write(p, n);
      return;
    }
    buf_.append(static_cast<const char*>(p), n);
    check();
  }
  template <class T>
  void bin(T v) {
    raw(&v, sizeof v);
  }
  void check() {
    if (buf_.size() >= kChunk) flush();
  }
  void flush() {
    file_.write(buf_.data(), buf_.size());
    buf_.clear();
  }

 private:
  static constexpr size_t kChunk = 1 << 20;
  AtomicFile& file_;
  std::string buf_;
};

// Opens `path` atomically, runs `body(out)`, and commits; throws ScriptError on failure.
template <class Body>
void writeFile(const std::string& path, Body&& body) {
  AtomicFile f;
  if (!f.open(path)) throw ScriptError(f.error());
  Out out(f);
  body(out);
  out.flush();
  if (!f.commit()) throw ScriptError(f.error());
}

// What a writer saves: Gmsh saves only the elements of entities in physical groups when
// groups exist (unless saveAll), and only the nodes those elements use. MSH 4.1, INP,
// BDF and UNV files keep the node and element tags; Medit, VTK and SU2 number the saved
// nodes densely in entity order (`dense`), MSH2 in tag order (see msh_write.cpp).
struct SaveSet {
  bool filter = false;      // physical groups decide what is saved
  std::vector<char> elems;  // per entity index: its elements are saved
  std::vector<char> nodes;  // per entity index: it has saved nodes
  std::vector<Tag> dense;   // node tag -> 1-based rank among saved nodes (0: not saved)
  size_t numNodes = 0;      // saved nodes
  size_t numElements = 0;   // saved elements (each once)
  bool saved(Tag node) const { return node < dense.size() && dense[node] != 0; }
};
// usedOnly: only the nodes of saved elements, also without physical groups (Gmsh's
// indexMeshVertices, used by the simple formats' writers).
SaveSet selectForSave(const Mesh& mesh, bool saveAll, bool usedOnly = false);

// Calls fn(entity, block) for every saved, non-empty block, in entity order and in an
// entity by family in Gmsh's order (the order of the element tags after renumbering).
template <class Fn>
void forSavedBlocks(const Mesh& mesh, const SaveSet& set, Fn&& fn) {
  const auto& ents = mesh.entities();
  for (size_t i = 0; i < ents.size(); i++) {
    if (!set.elems[i]) continue;
    for (Family fam : kGmshFamilyOrder)
      for (const ElementBlock& b : ents[i].blocks)
        if (b.size() && elementType(b.type).family == fam) fn(ents[i], b);
  }
}

// Calls fn(tag, xyz) for every saved node, in entity order (the order of set.dense).
template <class Fn>
void forSavedNodes(const Mesh& mesh, const SaveSet& set, Fn&& fn) {
  for (const MeshEntity& e : mesh.entities())
    for (size_t k = 0; k < e.numNodes(); k++)
      if (set.saved(e.nodeTags[k])) fn(e.nodeTags[k], &e.xyz[3 * k]);
}

// A physical group's name as Gmsh's solver writers (INP, UNV, SU2, KEY, Tochnog) give
// it: its name, else "Physical<Kind><tag>" (`kinds` names dimensions 0 to 3), with
// spaces made '_'.
std::string solverGroupName(const Mesh& mesh, int dim, int tag, const char* const kinds[4]);

// A file mapped in memory (read only); throws ScriptError when it cannot be read.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view text() const { return {data_, size_}; }

 private:
  const char* data_ = "";
  size_t size_ = 0;
  bool mapped_ = false;
};

// The 1-based line of offset `pos` in `text`.
int lineOf(std::string_view text, size_t pos);
// The location (file, line, column) of offset `pos` in `text`.
SourceLoc locOf(const std::string& path, std::string_view text, size_t pos);

}  // namespace geovm::mesh::io
