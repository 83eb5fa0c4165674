// Shared writer and reader helpers (see io_common.h) and the format dispatch of
// mesh_io.h.
#include "mesh/io/io_common.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>

#include "mesh/element_types.h"

namespace geovm::mesh {
namespace io {

SaveSet selectForSave(const Mesh& mesh, bool saveAll) {
  SaveSet s;
  const auto& ents = mesh.entities();
  s.filter = !saveAll && mesh.hasPhysicals();
  s.elems.assign(ents.size(), 0);
  s.nodes.assign(ents.size(), 0);
  Tag maxTag = mesh.maxNodeTag();
  s.dense.assign(maxTag + 1, 0);
  std::vector<char> used(maxTag + 1, s.filter ? 0 : 1);
  for (size_t i = 0; i < ents.size(); i++) {
    const MeshEntity& e = ents[i];
    s.elems[i] = !s.filter || !e.physicals.empty();
    if (!s.elems[i]) continue;
    for (const ElementBlock& b : e.blocks) {
      s.numElements += b.size();
      if (!s.filter) continue;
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

Format formatFromExtension(const std::string& path) {
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return Format::Unknown;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower((unsigned char)c));
  if (ext == "msh") return Format::Msh;
  if (ext == "unv") return Format::Unv;
  if (ext == "vtk") return Format::Vtk;
  if (ext == "stl") return Format::Stl;
  if (ext == "mesh") return Format::Medit;
  if (ext == "bdf" || ext == "nas") return Format::Bdf;
  if (ext == "inp") return Format::Inp;
  if (ext == "su2") return Format::Su2;
  return Format::Unknown;
}

const char* formatName(Format f) {
  switch (f) {
    case Format::Msh:
      return "msh";
    case Format::Unv:
      return "unv";
    case Format::Vtk:
      return "vtk";
    case Format::Stl:
      return "stl";
    case Format::Medit:
      return "mesh";
    case Format::Bdf:
      return "bdf";
    case Format::Inp:
      return "inp";
    case Format::Su2:
      return "su2";
    case Format::Auto:
      return "auto";
    default:
      return "unknown";
  }
}

void writeMesh(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  Format f = Format(s.format);
  if (f == Format::Auto) {
    f = formatFromExtension(path);
    if (f == Format::Unknown)
      throw ScriptError(fmt::format("unknown mesh file extension in '{}'", path));
  }
  switch (f) {
    case Format::Msh:
      if (s.mshVersion >= 3)
        writeMsh4(mesh, path, s);
      else
        writeMsh2(mesh, path, s);
      return;
    case Format::Unv:
      return writeUnv(mesh, path, s);
    case Format::Vtk:
      return writeVtk(mesh, path, s);
    case Format::Stl:
      return writeStl(mesh, path, s);
    case Format::Medit:
      return writeMedit(mesh, path, s);
    case Format::Bdf:
      return writeBdf(mesh, path, s);
    case Format::Inp:
      return writeInp(mesh, path, s);
    case Format::Su2:
      return writeSu2(mesh, path, s);
    default:
      throw ScriptError(
          fmt::format("mesh format {} is not implemented (writing '{}')", s.format, path));
  }
}

void readMesh(Mesh& mesh, const std::string& path) {
  Format f = formatFromExtension(path);
  if (f == Format::Stl) return readStl(mesh, path);
  if (f == Format::Msh) return readMsh(mesh, path);
  std::string head(io::MappedFile(path).text().substr(0, 64));
  if (head.rfind("$MeshFormat", 0) == 0) return readMsh(mesh, path);
  if (head.rfind("solid", 0) == 0) return readStl(mesh, path);
  if (f == Format::Unknown) throw ScriptError(fmt::format("'{}': unknown mesh file format", path));
  throw ScriptError(
      fmt::format("reading '{}': the {} format can be written, not read", path, formatName(f)));
}

}  // namespace geovm::mesh
