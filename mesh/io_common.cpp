// Shared writer and reader helpers (see io_common.h) and the format dispatch of
// mesh_io.h.
#include "mesh/io_common.h"

#include <fmt/format.h>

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
  bool dropped = false;
  for (size_t i = 0; i < ents.size(); i++) {
    const MeshEntity& e = ents[i];
    s.elems[i] = !s.filter || !e.physicals.empty();
    if (!s.elems[i]) {
      dropped |= e.numElements() > 0;
      continue;
    }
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
      if (!used[t]) {
        dropped = true;
        continue;
      }
      s.dense[t] = ++s.numNodes;
      s.nodes[i] = 1;
    }
    if (s.elems[i] && e.numElements()) s.nodes[i] = 1;
  }
  s.renumber = s.filter && dropped;
  return s;
}

std::string loadFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw ScriptError(fmt::format("cannot open file '{}': {}", path, std::strerror(errno)));
  std::string data;
  std::fseek(f, 0, SEEK_END);
  long n = std::ftell(f);
  std::fseek(f, 0, SEEK_SET);
  if (n > 0) {
    data.resize(size_t(n));
    size_t got = std::fread(data.data(), 1, data.size(), f);
    data.resize(got);
  }
  std::fclose(f);
  return data;
}

int lineOf(std::string_view text, size_t pos) {
  pos = std::min(pos, text.size());
  return 1 + int(std::count(text.begin(), text.begin() + pos, '\n'));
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
    case Format::Msh: return "msh";
    case Format::Unv: return "unv";
    case Format::Vtk: return "vtk";
    case Format::Stl: return "stl";
    case Format::Medit: return "mesh";
    case Format::Bdf: return "bdf";
    case Format::Inp: return "inp";
    case Format::Su2: return "su2";
    case Format::Auto: return "auto";
    default: return "unknown";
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
      if (s.mshVersion >= 3) writeMsh4(mesh, path, s);
      else writeMsh2(mesh, path, s);
      return;
    case Format::Unv: return writeUnv(mesh, path, s);
    case Format::Vtk: return writeVtk(mesh, path, s);
    case Format::Stl: return writeStl(mesh, path, s);
    case Format::Medit: return writeMedit(mesh, path, s);
    case Format::Bdf: return writeBdf(mesh, path, s);
    case Format::Inp: return writeInp(mesh, path, s);
    case Format::Su2: return writeSu2(mesh, path, s);
    default:
      throw ScriptError(fmt::format("mesh format {} is not implemented (writing '{}')", s.format, path));
  }
}

void readMesh(Mesh& mesh, const std::string& path) {
  Format f = formatFromExtension(path);
  if (f == Format::Stl) return readStl(mesh, path);
  if (f == Format::Msh) return readMsh(mesh, path);
  std::string head = io::loadFile(path).substr(0, 64);
  if (head.rfind("$MeshFormat", 0) == 0) return readMsh(mesh, path);
  if (head.rfind("solid", 0) == 0 || f == Format::Unknown) return readStl(mesh, path);
  throw ScriptError(fmt::format("reading '{}': the {} format can be written, not read", path,
                                formatName(f)));
}

}  // namespace geovm::mesh
