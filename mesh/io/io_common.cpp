// Shared writer and reader helpers (see io_common.h) and the format dispatch of
// mesh_io.h: one table of the formats (number, name, extensions, writer, reader).
#include "mesh/io/io_common.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <utility>
#include <vector>

#include "mesh/element_types.h"

namespace geovm::mesh {
namespace io {

SaveSet selectForSave(const Mesh& mesh, bool saveAll, bool usedOnly) {
  SaveSet s;
  const auto& ents = mesh.entities();
  s.filter = !saveAll && mesh.hasPhysicals();
  const bool mark = s.filter || usedOnly;
  s.elems.assign(ents.size(), 0);
  s.nodes.assign(ents.size(), 0);
  Tag maxTag = mesh.maxNodeTag();
  s.dense.assign(maxTag + 1, 0);
  std::vector<char> used(maxTag + 1, mark ? 0 : 1);
  for (size_t i = 0; i < ents.size(); i++) {
    const MeshEntity& e = ents[i];
    s.elems[i] = !s.filter || !e.physicals.empty();
    if (!s.elems[i]) continue;
    for (const ElementBlock& b : e.blocks) {
      s.numElements += b.size();
      if (!mark) continue;
      for (Tag t : b.nodes) {
        if (t > maxTag) throw ScriptError(fmt::format("element node {} does not exist", t));
        used[t] = 1;
      }
    }
  }
  for (size_t i = 0; i < ents.size(); i++) {
    const MeshEntity& e = ents[i];
    for (Tag t : e.nodeTags) {
      if (!used[t]) continue;
      s.dense[t] = ++s.numNodes;
      s.nodes[i] = 1;
    }
    if (s.elems[i]) s.nodes[i] = 1;  // a saved entity gets a node block, even empty
  }
  return s;
}

MappedFile::MappedFile(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw ScriptError(fmt::format("cannot open file '{}': {}", path, std::strerror(errno)));
  struct stat st;
  if (fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw ScriptError(fmt::format("cannot read file '{}'", path));
  }
  size_ = size_t(st.st_size);
  if (size_ > 0) {
    void* p = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) {
      ::close(fd);
      throw ScriptError(fmt::format("cannot read file '{}': {}", path, std::strerror(errno)));
    }
    data_ = static_cast<const char*>(p);
    mapped_ = true;
  }
  ::close(fd);
}

MappedFile::~MappedFile() {
  if (mapped_) munmap(const_cast<char*>(data_), size_);
}

std::string solverGroupName(const Mesh& mesh, int dim, int tag, const char* const kinds[4]) {
  auto it = mesh.physicalNames().find({dim, tag});
  std::string name =
      it != mesh.physicalNames().end() ? it->second : fmt::format("Physical{}{}", kinds[dim], tag);
  std::replace(name.begin(), name.end(), ' ', '_');
  return name;
}

int lineOf(std::string_view text, size_t pos) {
  pos = std::min(pos, text.size());
  return 1 + int(std::count(text.begin(), text.begin() + pos, '\n'));
}

SourceLoc locOf(const std::string& path, std::string_view text, size_t pos) {
  pos = std::min(pos, text.size());
  size_t bol = text.rfind('\n', pos == 0 ? 0 : pos - 1);
  bol = (bol == std::string_view::npos || pos == 0) ? 0 : bol + 1;
  return SourceLoc{path, lineOf(text, pos), int(pos - bol) + 1};
}

}  // namespace io

namespace {

// Writes MSH 4.1/4.0, 3 or 2.2/1 by Mesh.MshFileVersion (checkWritable refuses the others).
void writeMshAny(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  if (s.mshVersion >= 4)
    writeMsh4(mesh, path, s);
  else if (s.mshVersion >= 3)
    writeMsh3(mesh, path, s);
  else
    writeMsh2(mesh, path, s);
}

// The mesh file formats, one row each: Mesh.Format number, the name Gmsh prints, the
// file extensions, the writer and the reader (null: written only).
struct FormatRow {
  Format format;
  const char* name;
  std::vector<const char*> extensions;
  void (*write)(const Mesh&, const std::string&, const WriteSettings&);
  void (*read)(Mesh&, const std::string&, const ReadInfo&);
};

const std::vector<FormatRow>& formatTable() {
  static const std::vector<FormatRow> table = {
      {Format::Msh,
       "msh",
       {"msh", "msh1", "msh2", "msh22", "msh3", "msh4", "msh40", "msh41"},
       writeMshAny,
       readMsh},
      {Format::Unv, "unv", {"unv"}, writeUnv, nullptr},
      {Format::Vtk, "vtk", {"vtk"}, writeVtk, nullptr},
      {Format::Stl, "stl", {"stl"}, writeStl, readStl},
      {Format::Medit, "mesh", {"mesh"}, writeMedit, nullptr},
      {Format::Bdf, "bdf", {"bdf", "nas"}, writeBdf, nullptr},
      {Format::Inp, "inp", {"inp"}, writeInp, nullptr},
      {Format::Su2, "su2", {"su2"}, writeSu2, nullptr},
      {Format::Vrml, "wrl", {"wrl", "vrml"}, writeVrml, nullptr},
      {Format::Mail, "mail", {"mail"}, writeMail, nullptr},
      {Format::Ir3, "ir3", {"ir3"}, writeIr3, nullptr},
      {Format::Ply2, "ply2", {"ply2"}, writePly2, nullptr},
      {Format::Matlab, "m", {"m"}, writeMatlab, nullptr},
      {Format::Key, "key", {"key"}, writeKey, nullptr},
      {Format::Tochnog, "dat", {"dat"}, writeTochnog, nullptr},
      {Format::Diff, "diff", {"diff"}, writeDiff, nullptr},
      {Format::Neu, "neu", {"neu"}, writeNeu, nullptr},
      {Format::X3d, "x3d", {"x3d"}, writeX3d, nullptr},
      {Format::Pos, "pos", {"pos"}, writePos, nullptr},
  };
  return table;
}

const FormatRow* formatRow(Format f) {
  for (const FormatRow& r : formatTable())
    if (r.format == f) return &r;
  return nullptr;
}

}  // namespace

Format formatFromExtension(const std::string& path) {
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return Format::Unknown;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower((unsigned char)c));
  for (const FormatRow& r : formatTable())
    for (const char* e : r.extensions)
      if (ext == e) return r.format;
  return Format::Unknown;
}

namespace {

// Gmsh's mesh formats geovm does not write (refused by checkWritable): Mesh.Format
// number and name, which is also the file extension.
constexpr std::pair<int, const char*> kUnwritten[] = {
    {28, "p3d"}, {32, "cgns"}, {33, "med"}, {41, "celum"}};

}  // namespace

const char* formatName(Format f) {
  if (const FormatRow* r = formatRow(f)) return r->name;
  for (const auto& [number, name] : kUnwritten)
    if (int(f) == number) return name;
  return f == Format::Auto ? "auto" : "unknown";
}

std::string writtenFormats() {
  std::string s = "msh (MSH 4.1, 4.0, 3, 2.2 and 1)";
  for (const FormatRow& r : formatTable())
    if (r.format != Format::Msh) s += fmt::format(", {}", r.name);
  return s;
}

namespace {

// The format writeMesh writes `path` in, or the ScriptError saying it writes none.
Format writtenFormat(const std::string& path, const WriteSettings& s) {
  Format f = Format(s.format);
  if (f == Format::Auto) {
    f = formatFromExtension(path);
    const std::string ext = path.substr(path.find_last_of('.') + 1);
    for (const auto& [number, name] : kUnwritten)
      if (f == Format::Unknown && ext == name) f = Format(number);  // refused below
    if (f == Format::Unknown)
      throw ScriptError(fmt::format("unknown mesh file extension in '{}' (geovm writes {})", path,
                                    writtenFormats()));
  }
  if (!formatRow(f))
    throw ScriptError(
        fmt::format("mesh format {} ({}) is not implemented (writing '{}'; geovm "
                    "writes {})",
                    int(f), formatName(f), path, writtenFormats()));
  return f;
}

}  // namespace

namespace {

// The settings a file is written with: as Gmsh, a .msh1, .msh2, .msh22, .msh3, .msh4,
// .msh40 or .msh41 name written by its extension sets the MSH version.
WriteSettings withExtensionVersion(const std::string& path, const WriteSettings& s) {
  WriteSettings w = s;
  if (Format(s.format) != Format::Auto || formatFromExtension(path) != Format::Msh) return w;
  std::string ext = path.substr(path.find_last_of('.') + 1);
  for (char& c : ext) c = char(std::tolower((unsigned char)c));
  static constexpr std::pair<const char*, double> kVersions[] = {
      {"msh1", 1},   {"msh2", 2.2}, {"msh22", 2.2}, {"msh3", 3},
      {"msh4", 4.1}, {"msh40", 4},  {"msh41", 4.1}};
  for (const auto& [name, version] : kVersions)
    if (ext == name) w.mshVersion = version;
  return w;
}

}  // namespace

void checkWritable(const std::string& path, const WriteSettings& settings) {
  const WriteSettings s = withExtensionVersion(path, settings);
  const Format f = writtenFormat(path, s);
  // Gmsh writes MSH 4.0 for 4 (and 4.0), MSH 2.2 for 2.
  const double v = s.mshVersion;
  if (f == Format::Msh && v != 1 && v != 2 && v != 2.2 && v != 3 && v != 4 && v != 4.1)
    throw ScriptError(fmt::format(
        "MSH file version {:g} is not implemented (writing '{}'; geovm writes MSH 4.1, 4.0, 3, "
        "2.2 and 1)",
        v, path));
}

void writeMesh(const Mesh& mesh, const std::string& path, const WriteSettings& settings) {
  const WriteSettings s = withExtensionVersion(path, settings);
  checkWritable(path, s);  // an MSH version set by a script (say 3.5) is refused, not substituted
  formatRow(writtenFormat(path, s))->write(mesh, path, s);
}

void readMesh(Mesh& mesh, const std::string& path, const ReadInfo& info) {
  Format f = formatFromExtension(path);
  const FormatRow* r = formatRow(f);
  if (r && r->read) return r->read(mesh, path, info);
  std::string head(io::MappedFile(path).text().substr(0, 64));  // by content
  if (head.rfind("$MeshFormat", 0) == 0) return readMsh(mesh, path, info);
  if (head.rfind("solid", 0) == 0) return readStl(mesh, path, info);
  if (f == Format::Unknown) throw ScriptError(fmt::format("'{}': unknown mesh file format", path));
  throw ScriptError(
      fmt::format("reading '{}': the {} format can be written, not read", path, formatName(f)));
}

}  // namespace geovm::mesh
