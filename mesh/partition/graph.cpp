// The element graph and METIS (see graph.h). The neighbour order and the thresholds are
// Gmsh 4.8.4's, so that METIS, which is deterministic, gets the same graph and gives the
// same parts as gmsh for the same mesh and options.
#include "mesh/partition/graph.h"

#include <fmt/format.h>
#include <metis.h>

#include <algorithm>

#include "common/source_loc.h"

namespace geovm::mesh::partition {

size_t ElementStore::add(int t, Tag elementTag, const Tag* n, size_t count) {
  type.push_back(t);
  tag.push_back(elementTag);
  nodes.insert(nodes.end(), n, n + count);
  offset.push_back(nodes.size());
  return type.size() - 1;
}

namespace {

// How many primary nodes an element of family `a` must share with one of family `b` to
// be its neighbour in the dual graph (Gmsh's numCommonNodesInDualGraph).
int commonNodes(Family a, Family b) {
  if (b == Family::Point) return 1;
  switch (a) {
    case Family::Point: return 1;
    case Family::Line: return b == Family::Line ? 1 : 2;
    case Family::Triangle:
    case Family::Quadrangle:
      if (b == Family::Line || b == Family::Triangle || b == Family::Quadrangle) return 2;
      return a == Family::Triangle ? 3 : 4;
    case Family::Tetrahedron:
      if (b == Family::Line) return 2;
      return b == Family::Quadrangle ? 4 : 3;
    case Family::Hexahedron:
      if (b == Family::Line) return 2;
      return b == Family::Triangle ? 3 : 4;
    case Family::Prism:
    case Family::Pyramid:
      if (b == Family::Line) return 2;
      return (b == Family::Quadrangle || b == Family::Hexahedron) ? 4 : 3;
  }
  return 1;
}

}  // namespace

void buildDualGraph(const ElementStore& store, Graph& g, bool anyNode) {
  const size_t n = g.size();
  // graph vertices around each node (nodes renumbered densely)
  std::vector<size_t> nodeId;
  std::vector<int> count;
  Tag maxTag = 0;
  for (size_t e : g.elems) {
    const Tag* p = store.nodesOf(e);
    for (int k = 0; k < store.info(e).numCorners; k++) maxTag = std::max(maxTag, p[k]);
  }
  nodeId.assign(maxTag + 1, 0);
  size_t numIds = 0;
  for (size_t e : g.elems) {
    const Tag* p = store.nodesOf(e);
    for (int k = 0; k < store.info(e).numCorners; k++)
      if (!nodeId[p[k]]) nodeId[p[k]] = ++numIds;
  }
  std::vector<size_t> nptr(numIds + 2, 0);
  for (size_t i = 0; i < n; i++) {
    const Tag* p = store.nodesOf(g.elems[i]);
    for (int k = 0; k < store.info(g.elems[i]).numCorners; k++) nptr[nodeId[p[k]] + 1]++;
  }
  for (size_t i = 1; i < nptr.size(); i++) nptr[i] += nptr[i - 1];
  std::vector<int> nind(nptr.back());
  std::vector<size_t> fill(nptr.begin(), nptr.end() - 1);
  for (size_t i = 0; i < n; i++) {
    const Tag* p = store.nodesOf(g.elems[i]);
    for (int k = 0; k < store.info(g.elems[i]).numCorners; k++) nind[fill[nodeId[p[k]]]++] = int(i);
  }
  std::vector<int> marker(n, 0), nbrs;
  g.xadj.assign(1, 0);
  g.adjncy.clear();
  for (size_t i = 0; i < n; i++) {
    const Tag* p = store.nodesOf(g.elems[i]);
    nbrs.clear();
    for (int k = 0; k < store.info(g.elems[i]).numCorners; k++) {
      size_t id = nodeId[p[k]];
      for (size_t q = nptr[id]; q < nptr[id + 1]; q++) {
        int j = nind[q];
        if (j == int(i)) continue;
        if (marker[j] == 0) nbrs.push_back(j);
        marker[j]++;
      }
    }
    const Family fi = store.info(g.elems[i]).family;
    for (int j : nbrs) {
      int need = anyNode ? 1 : commonNodes(fi, store.info(g.elems[size_t(j)]).family);
      if (marker[j] >= need) g.adjncy.push_back(j);
      marker[j] = 0;
    }
    g.xadj.push_back(int(g.adjncy.size()));
  }
}

namespace {

// Gmsh's vertex weights (Graph::fillDefaultWeights): none when every weight is 1; the
// elements of the mesh's dimension 1 and the others 0 when any is -1; else by type.
std::vector<idx_t> weights(const ElementStore& store, const Graph& g, int meshDim,
                           const Settings& s) {
  const int w[] = {s.lineWeight,    s.triWeight,   s.quadWeight, s.tetWeight,
                   s.pyramidWeight, s.prismWeight, s.hexWeight};
  if (std::all_of(std::begin(w), std::end(w), [](int v) { return v == 1; })) return {};
  std::vector<idx_t> vw(g.size(), 1);
  const bool byDim = std::any_of(std::begin(w), std::end(w), [](int v) { return v == -1; });
  for (size_t i = 0; i < g.size(); i++) {
    const ElementType& t = store.info(g.elems[i]);
    if (byDim) {
      vw[i] = t.dim == meshDim ? 1 : 0;
      continue;
    }
    switch (t.family) {
      case Family::Line: vw[i] = s.lineWeight; break;
      case Family::Triangle: vw[i] = s.triWeight; break;
      case Family::Quadrangle: vw[i] = s.quadWeight; break;
      case Family::Tetrahedron: vw[i] = s.tetWeight; break;
      case Family::Pyramid: vw[i] = s.pyramidWeight; break;
      case Family::Prism: vw[i] = s.prismWeight; break;
      case Family::Hexahedron: vw[i] = s.hexWeight; break;
      default: vw[i] = 1;
    }
  }
  return vw;
}

// METIS's options from Gmsh's, with the description Gmsh logs.
std::string metisOptions(const Settings& s, idx_t* o) {
  METIS_SetDefaultOptions(o);
  std::string d = fmt::format("{} bit indices, ptype:", 8 * sizeof(idx_t));
  switch (s.metisAlgorithm) {
    case 1: o[METIS_OPTION_PTYPE] = METIS_PTYPE_RB, d += "rb"; break;
    case 2: o[METIS_OPTION_PTYPE] = METIS_PTYPE_KWAY, d += "kway"; break;
    default: d += "default";
  }
  d += ", ufactor:";
  if (s.metisMaxLoadImbalance >= 0) {
    o[METIS_OPTION_UFACTOR] = s.metisMaxLoadImbalance;
    d += std::to_string(s.metisMaxLoadImbalance);
  } else {
    d += "default";
  }
  d += ", ctype:";
  switch (s.metisEdgeMatching) {
    case 1: o[METIS_OPTION_CTYPE] = METIS_CTYPE_RM, d += "rm"; break;
    case 2: o[METIS_OPTION_CTYPE] = METIS_CTYPE_SHEM, d += "shem"; break;
    default: d += "default";
  }
  d += ", rtype:";
  switch (s.metisRefinement) {
    case 1: o[METIS_OPTION_RTYPE] = METIS_RTYPE_FM, d += "fm"; break;
    case 2: o[METIS_OPTION_RTYPE] = METIS_RTYPE_GREEDY, d += "greedy"; break;
    case 3: o[METIS_OPTION_RTYPE] = METIS_RTYPE_SEP2SIDED, d += "sep2sided"; break;
    case 4: o[METIS_OPTION_RTYPE] = METIS_RTYPE_SEP1SIDED, d += "sep1sided"; break;
    default: d += "default";
  }
  d += ", objtype:";
  switch (s.metisObjective) {
    case 1: o[METIS_OPTION_OBJTYPE] = METIS_OBJTYPE_CUT, d += "cut"; break;
    case 2: o[METIS_OPTION_OBJTYPE] = METIS_OBJTYPE_VOL, d += "vol"; break;
    default: d += "default";
  }
  d += ", minconn:";
  if (s.metisMinConn == 0 || s.metisMinConn == 1) {
    o[METIS_OPTION_MINCONN] = s.metisMinConn;
    d += std::to_string(s.metisMinConn);
  } else {
    d += "default";
  }
  o[METIS_OPTION_NUMBERING] = 0;
  return d;
}

}  // namespace

std::vector<int> runMetis(const ElementStore& store, const Graph& g, int meshDim, const Settings& s,
                          std::string& info, long long& edgeCut) {
  idx_t opts[METIS_NOPTIONS];
  info = metisOptions(s, opts);
  idx_t ne = idx_t(g.size()), ncon = 1, nparts = s.numPartitions, objval = 0;
  std::vector<idx_t> xadj(g.xadj.begin(), g.xadj.end()), adj(g.adjncy.begin(), g.adjncy.end());
  std::vector<idx_t> vw = weights(store, g, meshDim, s), epart(g.size(), 0);
  if (adj.empty()) adj.push_back(0);  // METIS reads adjncy[0] even for a graph without edges
  int err = opts[METIS_OPTION_PTYPE] == METIS_PTYPE_KWAY
                ? METIS_PartGraphKway(&ne, &ncon, xadj.data(), adj.data(),
                                      vw.empty() ? nullptr : vw.data(), nullptr, nullptr, &nparts,
                                      nullptr, nullptr, opts, &objval, epart.data())
                : METIS_PartGraphRecursive(&ne, &ncon, xadj.data(), adj.data(),
                                           vw.empty() ? nullptr : vw.data(), nullptr, nullptr,
                                           &nparts, nullptr, nullptr, opts, &objval, epart.data());
  if (err != METIS_OK)
    throw ScriptError(err == METIS_ERROR_INPUT    ? "METIS input error"
                      : err == METIS_ERROR_MEMORY ? "METIS memory error"
                                                  : "METIS error");
  edgeCut = objval;
  std::vector<int> part(epart.begin(), epart.end());
  correctParts(store, g, meshDim, part);
  return part;
}

void correctParts(const ElementStore& store, const Graph& g, int meshDim, std::vector<int>& part) {
  for (int up = 1; up < 4; up++)
    for (size_t j = 0; j < g.size(); j++) {
      const int dj = store.dim(g.elems[j]);
      if (dj == meshDim) continue;
      for (int k = g.xadj[j]; k < g.xadj[j + 1]; k++) {
        size_t nb = size_t(g.adjncy[size_t(k)]);
        if (dj == store.dim(g.elems[nb]) - up && part[j] != part[nb]) {
          part[j] = part[nb];
          break;
        }
      }
    }
}

std::vector<std::vector<size_t>> components(Graph g) {
  // Gmsh's walk: a visited adjacency entry is set to 0, so vertex 0 is only ever reached
  // as a start; isolated vertices start components of their own.
  std::vector<std::vector<size_t>> out;
  const size_t n = g.size();
  size_t start = 0, total = 0, isolatedSeen = 0;
  std::vector<char> in(n, 0);
  std::vector<size_t> stack;
  while (true) {
    std::vector<size_t> comp;
    stack.assign(1, start);
    auto take = [&](size_t v) {
      if (!in[v]) in[v] = 1, comp.push_back(v);
    };
    take(start);
    while (!stack.empty()) {
      size_t top = stack.back();
      stack.pop_back();
      take(top);
      for (int k = g.xadj[top]; k < g.xadj[top + 1]; k++)
        if (g.adjncy[size_t(k)] != 0) {
          stack.push_back(size_t(g.adjncy[size_t(k)]));
          g.adjncy[size_t(k)] = 0;
        }
    }
    for (size_t v : comp) in[v] = 2;  // the component is closed
    total += comp.size();
    out.push_back(std::move(comp));
    if (total >= n) break;
    start = 0;
    for (size_t i = 0; i < n && !start; i++)
      for (int k = g.xadj[i]; k < g.xadj[i + 1]; k++)
        if (g.adjncy[size_t(k)] != 0) {
          start = i;
          break;
        }
    if (!start) {
      size_t skip = 0;
      for (size_t i = 1; i < n; i++)
        if (g.xadj[i] == g.xadj[i + 1]) {
          if (skip == isolatedSeen) {
            start = i;
            isolatedSeen++;
            break;
          }
          skip++;
        }
      if (!start) break;  // nothing left to start from (cannot happen on a sane graph)
    }
  }
  return out;
}

}  // namespace geovm::mesh::partition
