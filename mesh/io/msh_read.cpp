// The MSH reader: formats 4.1 and 2.2 (2.0-2.2), ASCII and binary, into discrete mesh
// entities with their physical groups, names and periodic links. Errors name the file,
// the line (ASCII) or the byte offset (binary), and what was expected.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <map>
#include <unordered_map>

#include "mesh/element_types.h"
#include "mesh/io/io_common.h"

namespace geovm::mesh {
namespace {

class Reader {
 public:
  Reader(const std::string& path, std::string_view text, const ReadInfo& info)
      : path_(path), t_(text), info_(info) {}

  [[noreturn]] void fail(const std::string& what) const {
    if (binary_)  // no line: the file's name goes into the message, beside the offset
      throw ScriptError(SourceLoc{path_, 0, 0},
                        fmt::format("'{}', byte {}: {}", path_, pos_, what));
    throw ScriptError(io::locOf(path_, t_, tokenStart()), what);
  }
  // The start of the token at or before the cursor (where an error points).
  size_t tokenStart() const {
    size_t p = std::min(pos_, t_.size());
    while (p < t_.size() && std::isspace((unsigned char)t_[p])) p++;
    return p;
  }
  bool eof() {
    skipWs();
    return pos_ >= t_.size();
  }
  void skipWs() {
    while (pos_ < t_.size() &&
           (t_[pos_] == ' ' || t_[pos_] == '\n' || t_[pos_] == '\r' || t_[pos_] == '\t'))
      pos_++;
  }
  std::string_view word() {
    skipWs();
    size_t b = pos_;
    while (pos_ < t_.size() && !std::isspace((unsigned char)t_[pos_])) pos_++;
    return t_.substr(b, pos_ - b);
  }
  template <class T>
  T integer(const char* what) {
    skipWs();
    T v{};
    auto r = std::from_chars(t_.data() + pos_, t_.data() + t_.size(), v);
    if (r.ec != std::errc() ||
        (r.ptr < t_.data() + t_.size() && !std::isspace((unsigned char)*r.ptr)))
      fail(fmt::format("expected {} (an integer), found '{}'", what, peekWord()));
    pos_ = size_t(r.ptr - t_.data());
    return v;
  }
  double real(const char* what) {
    skipWs();
    double v = 0;
    auto r = std::from_chars(t_.data() + pos_, t_.data() + t_.size(), v);
    if (r.ec != std::errc())
      fail(fmt::format("expected {} (a number), found '{}'", what, peekWord()));
    pos_ = size_t(r.ptr - t_.data());
    return v;
  }
  std::string peekWord() {
    size_t save = pos_;
    std::string w(word().substr(0, 40));
    pos_ = save;
    return w.empty() ? "end of file" : w;
  }
  std::string restOfLine() {
    size_t e = t_.find('\n', pos_);
    if (e == std::string_view::npos) e = t_.size();
    std::string s(t_.substr(pos_, e - pos_));
    pos_ = std::min(e + 1, t_.size());
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
    return s;
  }
  void expect(std::string_view tok) {
    size_t save = pos_;
    std::string_view w = word();
    if (w != tok) {
      pos_ = save;
      fail(fmt::format("expected '{}', found '{}'", tok,
                       w.empty() ? "end of file" : std::string(w.substr(0, 40))));
    }
  }
  // Binary data: a single newline ends the ASCII line before it.
  void binaryStart() {
    if (pos_ < t_.size() && t_[pos_] == '\r') pos_++;
    if (pos_ < t_.size() && t_[pos_] == '\n') pos_++;
  }
  template <class T>
  T bin(const char* what) {
    if (pos_ + sizeof(T) > t_.size()) fail(fmt::format("unexpected end of file reading {}", what));
    T v;
    std::memcpy(&v, t_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  template <class T>
  void binArray(T* out, size_t n, const char* what) {
    if (n == 0) return;
    if (n > t_.size() || pos_ + n * sizeof(T) > t_.size())
      fail(fmt::format("unexpected end of file reading {}", what));
    std::memcpy(out, t_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  // Checks that `n` records of at least `binBytes` bytes (binary) or `textValues` numbers
  // (ASCII, two characters each at least) can fit in the rest of the file.
  size_t fits(size_t n, size_t binBytes, size_t textValues, const char* what) {
    size_t rest = t_.size() - std::min(pos_, t_.size());
    size_t each = binary_ ? binBytes : 2 * textValues;
    if (each && n > rest / each) {
      while (!binary_ && pos_ > 0 && std::isspace((unsigned char)t_[pos_ - 1])) pos_--;
      while (!binary_ && pos_ > 0 && !std::isspace((unsigned char)t_[pos_ - 1]))
        pos_--;  // at the count
      fail(fmt::format("wrong {}: {} does not fit in the file", what, n));
    }
    return n;
  }
  // `bytes` of binary data in place; the cursor moves past them.
  const char* binBlock(size_t bytes, const char* what) {
    if (pos_ + bytes > t_.size() || pos_ + bytes < pos_)
      fail(fmt::format("unexpected end of file reading {}", what));
    const char* p = t_.data() + pos_;
    pos_ += bytes;
    return p;
  }
  void skipSection(std::string_view name) {
    std::string end = "$End" + std::string(name.substr(1));
    size_t e = t_.find(end, pos_);
    if (e == std::string_view::npos) fail(fmt::format("missing '{}'", end));
    pos_ = e + end.size();
  }
  // A progress line, as Gmsh's readers print them.
  void note(const std::string& line) const {
    if (info_) info_(line);
  }
  bool binary_ = false;
  size_t mark_ = 0;       // start of the current record, for errors found after reading it
  size_t nodeCount_ = 0;  // nodes the $Nodes header announced (checked against the size)
  std::string path_;
  std::string_view t_;
  size_t pos_ = 0;
  const ReadInfo& info_;
};

// The "[ 30%] " Gmsh puts before a line printed while it reads nodes: the nodes read,
// in steps of 10%, counted only in files of more than 100,000 nodes (none for one node).
std::string progressPrefix(size_t read, size_t total) {
  if (total <= 1) return "";
  size_t p = 0;
  if (total > 100000)
    while (p < 100 && double(p) < 100.0 * double(read) / double(total)) p += 10;
  return fmt::format("[{:3}%] ", p);
}

// "1 node", "12 nodes": MSH 4's counts take the singular for one (and none).
std::string counted(size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n > 1 ? many : one);
}

// Node and element tags: strictly positive, and no larger than the file can justify.
// The mesh keeps tables indexed by node tag (mesh/mesh_data.h), so a tag above
// kDenseTags needs at least 1/kTagSpread as many nodes (elements) in the file: a
// 5 KB file cannot make geovm allocate gigabytes.
constexpr Tag kDenseTags = Tag(1) << 20;
constexpr Tag kTagSpread = 16;

// Fails (at `at`: the tag's token or bytes) when `tag` is not a tag a file of `count`
// nodes or elements (`items`) may hold; `what` names the tag.
void checkTag(Reader& r, Tag tag, size_t count, const char* items, const char* what, size_t at) {
  Tag limit = std::max(kDenseTags, Tag(count) * kTagSpread);  // count fits in the file
  if (tag != 0 && tag <= limit) return;
  r.pos_ = at;
  if (tag == 0) r.fail(fmt::format("{} 0: tags start at 1", what));
  r.fail(fmt::format("{} {} is too large for a file of {} {} (at most {})", what, tag, count, items,
                     limit));
}
void checkNodeTag(Reader& r, Tag tag, size_t at) {
  checkTag(r, tag, r.nodeCount_, "nodes", "node tag", at);
}
void checkElementTag(Reader& r, Tag tag, size_t count, size_t at) {
  checkTag(r, tag, count, "elements", "element tag", at);
}

// A node or element tag read as a signed int (binary MSH 2.2), at `at`.
Tag binaryTag(Reader& r, int t, size_t count, bool node, size_t at) {
  const char* what = node ? "node tag" : "element tag";
  if (t <= 0) {
    r.pos_ = at;
    r.fail(fmt::format("{} {}: tags start at 1", what, t));
  }
  checkTag(r, Tag(t), count, node ? "nodes" : "elements", what, at);
  return Tag(t);
}

const ElementType& typeOrFail(Reader& r, int type) {
  const ElementType* et = findElementType(type);
  if (!et) r.fail(fmt::format("unknown element type {}", type));
  return *et;
}

void readPhysicalNames(Reader& r, Mesh& mesh) {
  size_t n = r.integer<size_t>("the number of physical names");
  for (size_t i = 0; i < n; i++) {
    int dim = r.integer<int>("a physical dimension");
    int tag = r.integer<int>("a physical tag");
    r.skipWs();
    std::string rest = r.restOfLine();
    auto a = rest.find('"'), b = rest.rfind('"');
    if (a == std::string::npos || b == a) r.fail("expected a quoted physical name");
    mesh.physicalNames()[{dim, tag}] = rest.substr(a + 1, b - a - 1);
  }
  r.expect("$EndPhysicalNames");
}

// A size_t in ASCII or binary.
size_t count(Reader& r, const char* what) {
  return r.binary_ ? r.bin<size_t>(what) : r.integer<size_t>(what);
}

std::vector<int> intList(Reader& r, const char* what) {
  size_t n = r.fits(count(r, what), sizeof(int), 1, what);
  std::vector<int> v(n);
  if (r.binary_)
    r.binArray(v.data(), n, what);
  else
    for (int& x : v) x = r.integer<int>(what);
  return v;
}

// What follows an entity's tag (and, partitioned, its parent and partitions) in
// $Entities: its bounding box, physical tags and bounding entities.
void readEntityRest(Reader& r, MeshEntity& e) {
  const int d = e.dim;
  double box[6];
  int nb = d == 0 ? 3 : 6;
  for (int k = 0; k < nb; k++)
    box[k] = r.binary_ ? r.bin<double>("a bounding box") : r.real("a bounding box coordinate");
  if (d == 0) std::copy(box, box + 3, box + 3);
  std::copy(box, box + 3, e.box.min.begin());
  std::copy(box + 3, box + 6, e.box.max.begin());
  e.box.empty = false;
  e.physicals = intList(r, "physical tags");
  if (d > 0) e.boundary = intList(r, "bounding entity tags");
}

void readEntities4(Reader& r, Mesh& mesh) {
  if (r.binary_) r.binaryStart();
  size_t num[4];
  for (size_t& n : num) n = count(r, "the number of entities");
  r.note(counted(num[0] + num[1] + num[2] + num[3], "entity", "entities"));
  for (int d = 0; d < 4; d++)
    for (size_t i = 0; i < num[d]; i++) {
      int tag = r.binary_ ? r.bin<int>("an entity tag") : r.integer<int>("an entity tag");
      MeshEntity& e = mesh.entity(d, tag);
      e.discrete = true;
      readEntityRest(r, e);
    }
  r.expect("$EndEntities");
}

// $PartitionedEntities: the number of partitions, the ghost entities (tag, partition),
// then the partitioned entities, each with its parent and partitions before the box.
void readPartitionedEntities4(Reader& r, Mesh& mesh) {
  if (r.binary_) r.binaryStart();
  auto readInt = [&](const char* what) {
    return r.binary_ ? r.bin<int>(what) : r.integer<int>(what);
  };
  const size_t parts = count(r, "the number of partitions");
  if (parts > size_t(1) << 24) r.fail(fmt::format("wrong number of partitions: {}", parts));
  mesh.setNumPartitions(std::max(mesh.numPartitions(), int(parts)));
  r.note(fmt::format("{} partitions", parts));
  const size_t ghosts = r.fits(count(r, "the number of ghost entities"), 2 * sizeof(int), 2,
                               "number of ghost entities");
  std::vector<std::pair<int, int>> ghost(ghosts);
  for (auto& [tag, part] : ghost) {
    tag = readInt("a ghost entity tag");
    part = readInt("a ghost entity partition");
  }
  size_t num[4];
  for (size_t& n : num) n = count(r, "the number of partitioned entities");
  r.note(counted(num[0] + num[1] + num[2] + num[3], "partition entity", "partition entities"));
  for (int d = 0; d < 4; d++)
    for (size_t i = 0; i < num[d]; i++) {
      int tag = readInt("an entity tag");
      MeshEntity& e = mesh.entity(d, tag);
      e.discrete = true;
      e.parentDim = readInt("a parent dimension");
      e.parentTag = readInt("a parent tag");
      if (e.parentDim == 0 && e.parentTag == 0) e.parentDim = -1;
      e.partitions = intList(r, "partition numbers");
      if (e.partitions.empty())
        r.fail(fmt::format("partitioned entity ({}, {}) has no partition", d, tag));
      readEntityRest(r, e);
    }
  // a ghost entity has the dimension of the mesh: the highest partitioned one
  int top = 0;
  for (int d = 0; d < 4; d++)
    if (num[d]) top = d;
  for (auto [tag, part] : ghost) {
    MeshEntity& e = mesh.entity(top, tag);
    e.discrete = true;
    e.ghostPartition = part;
  }
  r.expect("$EndPartitionedEntities");
}

// $GhostElements: element tag, owner partition, the partitions it is a ghost cell of.
void readGhostElements4(Reader& r, Mesh& mesh) {
  if (r.binary_) r.binaryStart();
  auto readInt = [&](const char* what) {
    return r.binary_ ? r.bin<int>(what) : r.integer<int>(what);
  };
  const size_t n = r.fits(count(r, "the number of ghost elements"), 3 * sizeof(int), 3,
                          "number of ghost elements");
  std::map<int, MeshEntity*> byPart;
  for (MeshEntity& e : mesh.entities())
    if (e.isGhost()) byPart[e.ghostPartition] = &e;
  for (size_t i = 0; i < n; i++) {
    Tag tag = count(r, "a ghost element tag");
    int owner = readInt("a partition");
    size_t k = r.fits(count(r, "the number of ghost partitions"), sizeof(int), 1,
                      "number of ghost partitions");
    for (size_t j = 0; j < k; j++) {
      int p = readInt("a ghost partition");
      auto it = byPart.find(p);
      if (it == byPart.end()) r.fail(fmt::format("no ghost entity for partition {}", p));
      it->second->ghostCells.emplace_back(tag, owner);
    }
  }
  r.expect("$EndGhostElements");
}

void readNodes4(Reader& r, Mesh& mesh) {
  if (r.binary_) r.binaryStart();
  size_t blocks = count(r, "the number of node blocks");
  r.nodeCount_ = r.fits(count(r, "the number of nodes"), 32, 4, "number of nodes");
  r.note(counted(r.nodeCount_, "node", "nodes"));
  count(r, "the minimum node tag");
  count(r, "the maximum node tag");
  size_t read = 0;  // nodes of the blocks before
  for (size_t b = 0; b < blocks; b++) {
    int h[3];
    for (int& x : h)
      x = r.binary_ ? r.bin<int>("a node block header") : r.integer<int>("a node block header");
    size_t n =
        r.fits(count(r, "the number of nodes in the block"), 32, 4, "number of nodes in the block");
    if (h[0] < 0 || h[0] > 3) r.fail(fmt::format("wrong entity dimension {}", h[0]));
    if (!mesh.find(h[0], h[1])) {  // not in $Entities
      static const char* const kinds[] = {"point", "curve", "surface", "volume"};
      r.note(progressPrefix(read, r.nodeCount_) +
             fmt::format("Creating discrete {} {}", kinds[h[0]], h[1]));
      mesh.entity(h[0], h[1]).discrete = true;
    }
    read += n;
    MeshEntity& e = mesh.entity(h[0], h[1]);
    const int pd = h[2] ? h[0] : 0;
    const size_t w = size_t(3 + pd);
    size_t base = e.nodeTags.size();
    e.nodeTags.resize(base + n);
    if (r.binary_) {
      size_t at = r.pos_;
      r.binArray(e.nodeTags.data() + base, n, "node tags");
      for (size_t k = 0; k < n; k++) checkNodeTag(r, e.nodeTags[base + k], at + k * sizeof(Tag));
    }
    if (r.binary_ && pd == 0 && !e.hasParams) {  // the common case: copy the block as it is
      e.xyz.resize(3 * (base + n));
      r.binArray(e.xyz.data() + 3 * base, 3 * n, "node coordinates");
      continue;
    }
    std::vector<double> c(n * w);
    if (r.binary_) {
      r.binArray(c.data(), c.size(), "node coordinates");
    } else {
      for (size_t k = 0; k < n; k++) {
        size_t at = r.tokenStart();
        e.nodeTags[base + k] = r.integer<size_t>("a node tag");
        checkNodeTag(r, e.nodeTags[base + k], at);
      }
      for (double& x : c) x = r.real("a node coordinate");
    }
    if (pd && pd < 3) {
      if (base == 0)
        e.hasParams = true;
      else if (!e.hasParams)
        e.params.assign(size_t(e.dim) * base, 0.0), e.hasParams = true;
    }
    for (size_t k = 0; k < n; k++) {
      e.xyz.insert(e.xyz.end(), &c[k * w], &c[k * w] + 3);
      if (e.hasParams)
        for (int p = 0; p < e.dim; p++) e.params.push_back(pd ? c[k * w + 3 + p] : 0.0);
    }
  }
  r.expect("$EndNodes");
}

void readElements4(Reader& r, Mesh& mesh) {
  if (r.binary_) r.binaryStart();
  size_t blocks = count(r, "the number of element blocks");
  size_t total = r.fits(count(r, "the number of elements"), 16, 2, "number of elements");
  r.note(counted(total, "element", "elements"));
  count(r, "the minimum element tag");
  count(r, "the maximum element tag");
  for (size_t b = 0; b < blocks; b++) {
    int h[3];
    for (int& x : h)
      x = r.binary_ ? r.bin<int>("an element block header")
                    : r.integer<int>("an element block header");
    if (h[0] < 0 || h[0] > 3) r.fail(fmt::format("wrong entity dimension {}", h[0]));
    const ElementType& et = typeOrFail(r, h[2]);
    const size_t nn = size_t(et.numNodes);
    size_t n = count(r, "the number of elements in the block");
    r.fits(n, (nn + 1) * sizeof(Tag), nn + 1, "number of elements in the block");
    if (!mesh.find(h[0], h[1])) mesh.entity(h[0], h[1]).discrete = true;
    MeshEntity& e = mesh.entity(h[0], h[1]);
    ElementBlock& blk = e.block(h[2]);
    size_t t0 = blk.tags.size(), n0 = blk.nodes.size();
    blk.tags.resize(t0 + n);
    blk.nodes.resize(n0 + n * nn);
    if (r.binary_) {
      size_t at = r.pos_;
      const char* src = r.binBlock(n * (nn + 1) * sizeof(size_t), "elements");
      for (size_t k = 0; k < n; k++, src += (nn + 1) * sizeof(size_t)) {
        std::memcpy(&blk.tags[t0 + k], src, sizeof(size_t));
        std::memcpy(&blk.nodes[n0 + k * nn], src + sizeof(size_t), nn * sizeof(size_t));
        size_t rec = at + k * (nn + 1) * sizeof(Tag);
        checkElementTag(r, blk.tags[t0 + k], total, rec);
        for (size_t c = 0; c < nn; c++)
          checkNodeTag(r, blk.nodes[n0 + k * nn + c], rec + (c + 1) * sizeof(Tag));
      }
    } else {
      for (size_t k = 0; k < n; k++) {
        size_t at = r.tokenStart();
        blk.tags[t0 + k] = r.integer<size_t>("an element tag");
        checkElementTag(r, blk.tags[t0 + k], total, at);
        for (size_t c = 0; c < nn; c++) {
          at = r.tokenStart();
          blk.nodes[n0 + k * nn + c] = r.integer<size_t>("an element node tag");
          checkNodeTag(r, blk.nodes[n0 + k * nn + c], at);
        }
      }
    }
  }
  r.expect("$EndElements");
}

void readPeriodic(Reader& r, Mesh& mesh, bool msh2) {
  if (r.binary_) r.binaryStart();
  size_t n = count(r, "the number of periodic links");
  for (size_t i = 0; i < n; i++) {
    PeriodicLink p;
    int h[3];
    for (int& x : h)
      x = r.binary_ ? r.bin<int>("a periodic link") : r.integer<int>("a periodic link");
    p.dim = h[0], p.tag = h[1], p.masterTag = h[2];
    if (msh2) {
      r.skipWs();
      if (r.peekWord() == "Affine") {
        r.word();
        for (int k = 0; k < 16; k++) p.affine.push_back(r.real("an affine coefficient"));
      }
    } else {
      size_t na = r.fits(count(r, "the number of affine coefficients"), 8, 1,
                         "number of affine coefficients");
      p.affine.resize(na);
      if (r.binary_)
        r.binArray(p.affine.data(), na, "affine coefficients");
      else
        for (double& v : p.affine) v = r.real("an affine coefficient");
    }
    size_t m = r.fits(count(r, "the number of corresponding nodes"), 16, 2,
                      "number of corresponding nodes");
    p.nodes.resize(m);
    if (r.binary_)
      r.binArray(reinterpret_cast<Tag*>(p.nodes.data()), 2 * m, "corresponding nodes");
    else
      for (auto& [a, b] : p.nodes) {
        a = r.integer<size_t>("a node tag");
        b = r.integer<size_t>("a master node tag");
      }
    mesh.periodic().push_back(std::move(p));
  }
  r.expect("$EndPeriodic");
}

// MSH2 state: the nodes, and for each the lowest-dimensional entity whose elements use
// it (the entity the node is classified on).
struct Msh2Nodes {
  std::vector<Tag> tags;
  std::vector<double> xyz;
  std::vector<size_t> where;               // node tag -> index in tags (kNone: undefined)
  std::vector<std::pair<int, int>> owner;  // node tag -> (dim, tag); dim -1: unused
  static constexpr size_t kNone = ~size_t(0);
};

// MSH 2 $Nodes, or MSH 1 $NOD (ASCII only, ended by $ENDNOD: `end`).
void readNodes2(Reader& r, Msh2Nodes& nodes, const char* end = "$EndNodes") {
  size_t n = r.integer<size_t>("the number of nodes");
  r.nodeCount_ = r.fits(n, 28, 4, "number of nodes");
  r.note(fmt::format("{} nodes", n));
  if (r.binary_) r.binaryStart();
  for (size_t k = 0; k < n; k++) {
    if (r.binary_) {
      size_t at = r.pos_;
      nodes.tags.push_back(binaryTag(r, r.bin<int>("a node tag"), n, true, at));
      double c[3];
      r.binArray(c, 3, "node coordinates");
      nodes.xyz.insert(nodes.xyz.end(), c, c + 3);
    } else {
      size_t at = r.tokenStart();
      nodes.tags.push_back(r.integer<size_t>("a node tag"));
      checkNodeTag(r, nodes.tags.back(), at);
      for (int c = 0; c < 3; c++) nodes.xyz.push_back(r.real("a node coordinate"));
    }
  }
  r.expect(end);
  Tag maxTag = 0;
  for (Tag t : nodes.tags) maxTag = std::max(maxTag, t);
  nodes.where.assign(maxTag + 1, Msh2Nodes::kNone);
  nodes.owner.assign(maxTag + 1, {-1, 0});
  for (size_t i = 0; i < nodes.tags.size(); i++) nodes.where[nodes.tags[i]] = i;
}

// Adds one MSH2 element to its entity: an element repeated for another physical group
// of the same entity (Gmsh writes one copy per group) only adds the group.
void addElement2(Reader& r, Mesh& mesh, Msh2Nodes& n2, const ElementType& et, Tag tag,
                 const int* tags, int ntags, const Tag* nodes) {
  int phys = ntags > 0 ? tags[0] : 0;
  int elem = ntags > 1 ? tags[1] : 1;
  // partitioned MSH2: the number of partitions, the element's, then its ghosts (negative)
  if (ntags > 3 && tags[2] > 0 && tags[3] != 0)
    mesh.partitionTags().emplace_back(tag, std::abs(tags[3]));
  for (int i = 0; i < et.numNodes; i++) {
    Tag t = nodes[i];
    if (t >= n2.where.size() || n2.where[t] == Msh2Nodes::kNone) {
      r.pos_ = r.mark_;
      r.fail(fmt::format("element {} uses node {}, which is not defined", tag, t));
    }
    if (n2.owner[t].first < 0 || n2.owner[t].first > et.dim) n2.owner[t] = {et.dim, elem};
  }
  MeshEntity& e = mesh.entity(et.dim, elem);
  e.discrete = true;
  if (phys != 0) {
    if (e.physicals.empty())
      e.physicals.push_back(phys);
    else if (std::abs(e.physicals[0]) != std::abs(phys)) {
      if (std::find(e.physicals.begin(), e.physicals.end(), phys) == e.physicals.end())
        e.physicals.push_back(phys);
      return;
    }
  }
  ElementBlock& b = e.block(et.id);
  b.tags.push_back(tag);
  b.nodes.insert(b.nodes.end(), nodes, nodes + et.numNodes);
}

void readElements2(Reader& r, Mesh& mesh, Msh2Nodes& n2) {
  size_t n = r.fits(r.integer<size_t>("the number of elements"), 8, 4, "number of elements");
  r.note(fmt::format("{} elements", n));
  std::vector<int> tags;
  std::vector<Tag> nodes;
  if (r.binary_) {
    r.binaryStart();
    std::vector<int> rec;
    for (size_t done = 0; done < n;) {
      int type = r.bin<int>("an element type"), num = r.bin<int>("an element count"),
          nt = r.bin<int>("a tag count");
      const ElementType& et = typeOrFail(r, type);
      if (num < 0 || nt < 0) r.fail("wrong element group header");
      if (num == 0) continue;  // nothing to read, whatever its tag count says
      size_t each = (size_t(nt) + 1 + size_t(et.numNodes)) * sizeof(int);
      if (size_t(num) > (r.t_.size() - std::min(r.pos_, r.t_.size())) / each)
        r.fail(
            fmt::format("an element group of {} with {} tags and {} nodes each does not fit in "
                        "the file",
                        num, nt, et.numNodes));
      rec.resize(size_t(1 + nt + et.numNodes));
      for (int k = 0; k < num; k++) {
        r.mark_ = r.pos_;
        r.binArray(rec.data(), rec.size(), "an element");
        nodes.resize(size_t(et.numNodes));
        for (int i = 0; i < et.numNodes; i++)  // a negative node is no node
          nodes[size_t(i)] = Tag(std::max(0, rec[size_t(1 + nt + i)]));
        Tag tag = binaryTag(r, rec[0], n, false, r.mark_);
        addElement2(r, mesh, n2, et, tag, rec.data() + 1, nt, nodes.data());
      }
      done += size_t(num);
    }
  } else {
    for (size_t k = 0; k < n; k++) {
      r.mark_ = r.tokenStart();
      Tag tag = r.integer<size_t>("an element tag");
      checkElementTag(r, tag, n, r.mark_);
      const ElementType& et = typeOrFail(r, r.integer<int>("an element type"));
      size_t ntAt = r.tokenStart();
      int nt = r.integer<int>("the number of element tags");
      if (nt < 0 || size_t(nt) > r.t_.size() - std::min(r.pos_, r.t_.size())) {
        r.pos_ = ntAt;
        r.fail(fmt::format("wrong number of element tags: {} does not fit in the file", nt));
      }
      tags.resize(size_t(nt));
      for (int& t : tags) t = r.integer<int>("an element tag");
      nodes.resize(size_t(et.numNodes));
      for (Tag& t : nodes) t = r.integer<size_t>("an element node tag");
      addElement2(r, mesh, n2, et, tag, tags.data(), nt, nodes.data());
    }
  }
  r.expect("$EndElements");
}

// MSH 1 $ELM (Gmsh's first format, still read by Gmsh 4.8.4): per element its tag, type,
// physical region, elementary region, number of nodes and the nodes; the number of nodes
// must be the type's.
void readElements1(Reader& r, Mesh& mesh, Msh2Nodes& n2) {
  size_t n = r.fits(r.integer<size_t>("the number of elements"), 10, 4, "number of elements");
  r.note(fmt::format("{} elements", n));
  std::vector<Tag> nodes;
  for (size_t k = 0; k < n; k++) {
    r.mark_ = r.tokenStart();
    Tag tag = r.integer<size_t>("an element tag");
    checkElementTag(r, tag, n, r.mark_);
    const ElementType& et = typeOrFail(r, r.integer<int>("an element type"));
    int regions[2];
    regions[0] = r.integer<int>("a physical region");
    regions[1] = r.integer<int>("an elementary region");
    size_t countAt = r.tokenStart();
    int count = r.integer<int>("the number of nodes");
    if (count != et.numNodes) {
      r.pos_ = countAt;
      r.fail(fmt::format("element {}: {} nodes where its type has {}", tag, count, et.numNodes));
    }
    nodes.resize(size_t(et.numNodes));
    for (Tag& t : nodes) t = r.integer<size_t>("an element node tag");
    addElement2(r, mesh, n2, et, tag, regions, 2, nodes.data());
  }
  r.expect("$ENDELM");
}

// Classifies the MSH2 nodes on their entities, in increasing tag order (nodes used by
// no element are dropped, as Gmsh does).
void classifyNodes2(Mesh& mesh, const Msh2Nodes& n2) {
  for (Tag t = 0; t < n2.owner.size(); t++) {
    auto [dim, tag] = n2.owner[t];
    if (dim < 0) continue;
    const double* x = &n2.xyz[3 * n2.where[t]];
    mesh.entity(dim, tag).addNode(t, x[0], x[1], x[2]);
  }
}

void readMshText(Mesh& mesh, const std::string& path, std::string_view text, const ReadInfo& info) {
  Reader r(path, text, info);
  double version = 0;
  bool msh2 = false;
  Msh2Nodes nodes2;
  while (!r.eof()) {
    size_t secPos = r.pos_;
    std::string_view sec = r.word();
    if (sec == "$MeshFormat") {
      size_t versionPos = r.tokenStart();
      version = r.real("the MSH version");
      int fileType = r.integer<int>("the file type (0 ASCII, 1 binary)");
      int dataSize = r.integer<int>("the data size");
      if (dataSize != 8)
        r.fail(fmt::format("data size {} is not supported (expected 8)", dataSize));
      if (!((version >= 2.0 && version < 3.0) || (version >= 4.1 && version < 5.0))) {
        r.pos_ = versionPos;
        r.fail(fmt::format("MSH version {} is not supported (expected 4.1 or 2.2)", version));
      }
      msh2 = version < 3.0;
      r.binary_ = false;
      if (fileType == 1) {
        r.binaryStart();
        int one = r.bin<int>("the endianness mark");
        if (one != 1) r.fail("byte-swapped binary MSH files are not supported");
        r.binary_ = true;
      }
      r.expect("$EndMeshFormat");
    } else if (sec == "$NOD" || sec == "$NOE") {  // MSH 1: no $MeshFormat
      version = 1;
      msh2 = true;  // nodes and elements classified as MSH 2's
      readNodes2(r, nodes2, sec == "$NOD" ? "$ENDNOD" : "$ENDNOE");
    } else if (sec == "$ELM" && version == 1) {
      readElements1(r, mesh, nodes2);
    } else if (version == 0) {
      r.pos_ = secPos;
      r.fail(fmt::format("expected '$MeshFormat' (or MSH 1's '$NOD'), found '{}'", sec));
    } else if (sec == "$PhysicalNames") {
      bool b = r.binary_;
      r.binary_ = false;
      readPhysicalNames(r, mesh);
      r.binary_ = b;
    } else if (sec == "$Entities" && !msh2) {
      readEntities4(r, mesh);
    } else if (sec == "$Nodes") {
      if (msh2)
        readNodes2(r, nodes2);
      else
        readNodes4(r, mesh);
    } else if (sec == "$Elements") {
      if (msh2) {
        readElements2(r, mesh, nodes2);
      } else {
        readElements4(r, mesh);
      }
    } else if (sec == "$Periodic") {
      readPeriodic(r, mesh, msh2);
    } else if (sec == "$PartitionedEntities" && !msh2) {
      readPartitionedEntities4(r, mesh);
    } else if (sec == "$GhostElements" && !msh2) {
      readGhostElements4(r, mesh);
    } else if (sec == "$PartitionedEntities" || sec == "$GhostElements" ||
               sec == "$Parametrizations") {
      r.pos_ = secPos;
      r.fail(fmt::format("section '{}' is not supported", sec));
    } else if (!sec.empty() && sec[0] == '$') {
      r.skipSection(sec);  // post-processing data and user sections
    } else {
      r.pos_ = secPos;
      r.fail(fmt::format("expected a section ('$Nodes', '$Elements', ...), found '{}'", sec));
    }
  }
  if (version == 0) r.fail("expected '$MeshFormat' (or MSH 1's '$NOD')");
  if (msh2) classifyNodes2(mesh, nodes2);
  if (msh2) mesh.updateBoundingBoxes();
}

}  // namespace

void readMsh(Mesh& mesh, const std::string& path, const ReadInfo& info) {
  io::MappedFile file(path);
  readMshText(mesh, path, file.text(), info);
}

}  // namespace geovm::mesh
