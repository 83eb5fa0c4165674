// The partition topology as a GetDP file (Mesh.PartitionTopologyFile, -part_topo_pro:
// NAME_topology.pro beside a partitioned MSH file), as gmsh 4.8.4 writes it: the groups
// Part~{dim}~{parent physical}~{partitions...} of the partitions' physical groups (named
// _part{..}_physical{..}_dim{..}), then Omega~{i} (the parts of the highest dimension),
// Sigma~{i}~{j} and Sigma~{i} (the boundaries between two parts), D() and D~{i}() (the
// parts and each one's neighbours).
#include <fmt/format.h>

#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "common/source_loc.h"
#include "mesh/partition/partition.h"

namespace geovm::mesh::partition {

namespace {

struct PartGroup {
  int parentPhysical = 0;
  std::vector<int> partitions;
};

// The parent's physical tag and the partitions of a name _part{1,2}_physical{3}_dim{1};
// false for other names.
bool parseName(const std::string& name, PartGroup& g) {
  if (name.empty() || name[0] != '_') return false;
  const size_t p = name.find("_part{"), q = name.find("_physical{");
  if (p == std::string::npos || q == std::string::npos) return false;
  const size_t pe = name.find('}', p), qe = name.find('}', q);
  std::string parts = name.substr(p + 6, pe - p - 6);
  for (size_t at = 0; at <= parts.size();) {
    size_t comma = parts.find(',', at);
    if (comma == std::string::npos) comma = parts.size();
    g.partitions.push_back(std::atoi(parts.substr(at, comma - at).c_str()));
    at = comma + 1;
  }
  g.parentPhysical = std::atoi(name.substr(q + 10, qe - q - 10).c_str());
  return true;
}

// `Name = Region[{a, b}];` lines' lists: the group names joined by ", ".
std::string joined(const std::vector<int>& groups, const std::map<int, std::string>& names) {
  std::string s;
  for (size_t i = 0; i < groups.size(); i++) s += (i ? ", " : "") + names.at(groups[i]);
  return s;
}

}  // namespace

std::string topologyFilePath(const std::string& mshPath) {
  const size_t slash = mshPath.find_last_of('/');
  const size_t dot = mshPath.find_last_of('.');
  const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (ext ? mshPath.substr(0, dot) : mshPath) + "_topology.pro";
}

void writeTopologyFile(const Mesh& mesh, const std::string& path) {
  std::map<int, PartGroup> byDim[4];  // physical tag -> its parts, per dimension
  for (const MeshEntity& e : mesh.entities())
    for (int ph : e.physicals) {
      auto it = mesh.physicalNames().find({e.dim, std::abs(ph)});
      PartGroup g;
      if (it != mesh.physicalNames().end() && parseName(it->second, g))
        byDim[e.dim].emplace(std::abs(ph), g);
    }
  std::string out = "Group{\n  // Part~{dim}~{parentPhysicalTag}~{part1}~{part2}~...\n\n";
  std::map<int, std::string> names[4];
  for (int d = 3; d >= 0; d--) {
    out += fmt::format("  // Dim {}\n", d);
    for (const auto& [tag, g] : byDim[d]) {
      std::string name = fmt::format("Part~{{{}}}~{{{}}}", d, g.parentPhysical);
      for (int p : g.partitions) name += fmt::format("~{{{}}}", p);
      names[d][tag] = name;
      out += fmt::format("  {} = Region[{{{}}}];\n", name, tag);
    }
    out += "\n";
  }
  out += "  // Global names\n\n";
  int top = 0;
  for (int d = 3; d >= 0; d--)
    if (!byDim[d].empty()) {
      top = d;
      break;
    }
  std::map<int, std::vector<int>> omegas, sigmas;
  std::map<std::pair<int, int>, std::vector<int>> sigmasIJ;
  std::map<int, std::set<int>> neighbours;
  for (const auto& [tag, g] : byDim[top])
    if (g.partitions.size() == 1) omegas[g.partitions[0]].push_back(tag);
  out += "  // Omega\n";
  for (const auto& [p, groups] : omegas)
    out += fmt::format("  Omega~{{{}}} = Region[{{{}}}];\n", p, joined(groups, names[top]));
  out += "\n";
  if (top > 0) {
    for (const auto& [tag, g] : byDim[top - 1]) {
      if (g.partitions.size() != 2) continue;
      const int a = g.partitions[0], b = g.partitions[1];
      sigmasIJ[{a, b}].push_back(tag), sigmasIJ[{b, a}].push_back(tag);
      sigmas[a].push_back(tag), sigmas[b].push_back(tag);
      neighbours[a].insert(b), neighbours[b].insert(a);
    }
    out += "  // Sigma\n";
    for (const auto& [ij, groups] : sigmasIJ)
      out += fmt::format("  Sigma~{{{}}}~{{{}}} = Region[{{{}}}];\n", ij.first, ij.second,
                         joined(groups, names[top - 1]));
    out += "\n";
    for (const auto& [p, groups] : sigmas)
      out += fmt::format("  Sigma~{{{}}} = Region[{{{}}}];\n", p, joined(groups, names[top - 1]));
    out += "\n";
  }
  out += "  D() = {";
  for (int i = 1; i <= mesh.numPartitions(); i++) out += fmt::format("{}{}", i > 1 ? ", " : "", i);
  out += "};\n";
  if (top > 0)
    for (int i = 1; i <= mesh.numPartitions(); i++) {
      std::string list;
      for (int n : neighbours[i]) list += fmt::format("{}{}", list.empty() ? "" : ", ", n);
      out += fmt::format("  D~{{{}}}() = {{{}}};\n", i, list);
    }
  out += "}\n\n";
  if (std::string err = writeFileAtomically(path, out); !err.empty()) throw ScriptError(err);
}

}  // namespace geovm::mesh::partition
