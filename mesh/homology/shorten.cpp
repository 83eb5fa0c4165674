// Shorter (co)homology representatives (see shorten.h).
#include "mesh/homology/shorten.h"

#include <algorithm>
#include <cstdlib>
#include <unordered_map>

namespace geovm::mesh::homology {
namespace {

using Entry = std::pair<int, long long>;

// a + s b, both sorted by cell.
std::vector<Entry> sum(const std::vector<Entry>& a, const std::vector<Entry>& b, long long s) {
  std::vector<Entry> out;
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
      out.push_back(a[i++]);
    } else if (i == a.size() || b[j].first < a[i].first) {
      out.push_back({b[j].first, s * b[j].second}), ++j;
    } else {
      const long long v = a[i].second + s * b[j].second;
      if (v != 0) out.push_back({a[i].first, v});
      ++i, ++j;
    }
  }
  return out;
}

// The relative complex (no subdomain cell) as two adjacency lists in CSR: down[c] the
// boundary of c (its coboundary for cochains), up[c] the transpose.
struct Adjacency {
  std::vector<std::uint32_t> downOff, upOff;
  std::vector<Entry> down, up;

  Adjacency(const CellComplex& cx, bool dual) {
    const int n = cx.size();
    std::vector<std::vector<Entry>> d(n), u(n);
    for (int c = 0; c < n; ++c) {
      if (cx.subdomain[c]) continue;
      for (auto i = cx.bdOffset[c]; i < cx.bdOffset[c + 1]; ++i) {
        const int f = cx.bdCell[i];
        if (cx.subdomain[f]) continue;
        (dual ? d[f] : d[c]).push_back({dual ? c : f, cx.bdCoef[i]});
        (dual ? u[c] : u[f]).push_back({dual ? f : c, cx.bdCoef[i]});
      }
    }
    flatten(d, downOff, down);
    flatten(u, upOff, up);
  }

  static void flatten(const std::vector<std::vector<Entry>>& rows, std::vector<std::uint32_t>& off,
                      std::vector<Entry>& out) {
    off.assign(1, 0);
    for (const auto& r : rows) {
      out.insert(out.end(), r.begin(), r.end());
      off.push_back(std::uint32_t(out.size()));
    }
  }
};

// Greedy descent on one chain: the boundary of a cell next to it is added (or taken
// away) when that makes it smaller (its elements' total length, area or volume), until
// no such cell is left.
void shortenChain(const Adjacency& a, const std::vector<double>& measure,
                  std::vector<Entry>& chain) {
  std::unordered_map<int, long long> c(chain.begin(), chain.end());
  double scale = 0;
  for (const auto& [cell, v] : chain) scale = std::max(scale, measure[cell]);
  const double tol = 1e-9 * scale;
  auto gain = [&](int t, long long s) {
    double d = 0;
    for (auto i = a.downOff[t]; i < a.downOff[t + 1]; ++i) {
      auto it = c.find(a.down[i].first);
      const long long v = it == c.end() ? 0 : it->second;
      d += double(std::llabs(v + s * a.down[i].second) - std::llabs(v)) * measure[a.down[i].first];
    }
    return d;
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> cells;
    for (const auto& [cell, v] : c) cells.push_back(cell);
    std::sort(cells.begin(), cells.end());
    for (int x : cells)
      for (auto i = a.upOff[x]; i < a.upOff[x + 1]; ++i) {
        const int t = a.up[i].first;
        for (long long s : {1LL, -1LL}) {
          if (gain(t, s) >= -tol) continue;
          for (auto j = a.downOff[t]; j < a.downOff[t + 1]; ++j) {
            long long& v = c[a.down[j].first];
            v += s * a.down[j].second;
            if (v == 0) c.erase(a.down[j].first);
          }
          changed = true;
        }
      }
  }
  chain.assign(c.begin(), c.end());
  std::sort(chain.begin(), chain.end());
}

}  // namespace

void shortenChains(const CellComplex& cx, bool dual, std::vector<Generator>& gens) {
  if (gens.empty()) return;
  const Adjacency a(cx, dual);
  for (Generator& g : gens) shortenChain(a, cx.measure, g.chain);
}

// Replaces a free generator g by g plus a combination (coefficients -1, 0, 1) of the
// other free generators of its dimension when that makes it smaller: a unimodular
// change, so still a basis, of shorter representatives (the last generators found often
// carry the others). All combinations up to 6 others, single ones above.
void shortenBasis(std::vector<Generator>& gens, const std::vector<double>& measure) {
  auto weight = [&](const std::vector<Entry>& c) {
    double w = 0;
    for (const Entry& e : c) w += double(std::llabs(e.second)) * measure[e.first];
    return w;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (Generator& g : gens) {
      if (g.torsion != 1) continue;
      std::vector<const Generator*> others;
      for (const Generator& b : gens)
        if (&b != &g && b.dim == g.dim && b.torsion == 1) others.push_back(&b);
      const bool all = others.size() <= 6;
      int combos = 1;
      for (std::size_t i = 0; i < others.size(); ++i) combos *= all ? 3 : 1;
      double best = weight(g.chain) * (1 - 1e-9);
      std::vector<Entry> bestChain;
      auto consider = [&](std::vector<Entry> c) {
        const double w = weight(c);
        if (w < best) best = w, bestChain = std::move(c);
      };
      if (all) {
        for (int k = 1; k < combos; ++k) {
          std::vector<Entry> c = g.chain;
          for (int i = 0, m = k; i < int(others.size()); ++i, m /= 3)
            if (m % 3) c = sum(c, others[i]->chain, m % 3 == 1 ? 1 : -1);
          consider(std::move(c));
        }
      } else {
        for (const Generator* b : others)
          for (long long sg : {1LL, -1LL}) consider(sum(g.chain, b->chain, sg));
      }
      if (!bestChain.empty()) g.chain = std::move(bestChain), changed = true;
    }
  }
}

}  // namespace geovm::mesh::homology
