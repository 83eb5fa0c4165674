// Exact reduction of a chain complex to its (co)homology bases (see reduction.h).
#include "mesh/homology/reduction.h"

#include "mesh/homology/shorten.h"

#include <algorithm>
#include <cstdlib>
#include <deque>

namespace geovm::mesh::homology {
namespace {

using Entry = std::pair<int, long long>;  // (cell, coefficient)
using Row = std::vector<Entry>;

// One change of a cell's expansion: expansion(c) += w * expansion(b), with b's
// expansion as it is at that moment.
struct Event {
  int c, b;
  long long w;
};

long long* find(Row& r, int cell) {
  for (Entry& e : r)
    if (e.first == cell) return &e.second;
  return nullptr;
}

void erase(Row& r, int cell) {
  auto it = std::find_if(r.begin(), r.end(), [cell](const Entry& e) { return e.first == cell; });
  if (it != r.end()) *it = r.back(), r.pop_back();
}

// The working complex: down[c] is the boundary of c (the coboundary for cohomology),
// up[c] its transpose.
class Reducer {
 public:
  Reducer(const CellComplex& cx, bool dual) : cx_(cx), down_(cx.size()), up_(cx.size()) {
    alive_.assign(cx.size(), 0);
    for (int c = 0; c < cx.size(); ++c) alive_[c] = !cx.subdomain[c];
    for (int c = 0; c < cx.size(); ++c) {
      if (!alive_[c]) continue;
      for (auto i = cx.bdOffset[c]; i < cx.bdOffset[c + 1]; ++i) {
        const int f = cx.bdCell[i];
        if (!alive_[f]) continue;  // relative: the subdomain's cells are gone
        Row& d = dual ? down_[f] : down_[c];
        Row& u = dual ? up_[c] : up_[f];
        d.push_back({dual ? c : f, cx.bdCoef[i]});
        u.push_back({dual ? f : c, cx.bdCoef[i]});
      }
    }
  }

  void run() {
    for (int c = 0; c < cx_.size(); ++c)
      if (alive_[c]) queue_.push_back(c);
    coqueue_ = queue_;
    while (true) {
      // Free faces first: they leave the other cells' expansions as they are.
      while (!queue_.empty()) {
        const int c = queue_.front();
        queue_.pop_front();
        if (alive_[c] && up_[c].size() == 1 && std::llabs(up_[c][0].second) == 1)
          eliminate(c, up_[c][0].first);
      }
      bool done = false;
      while (!coqueue_.empty() && !done) {
        const int c = coqueue_.front();
        coqueue_.pop_front();
        if (alive_[c] && down_[c].size() == 1 && std::llabs(down_[c][0].second) == 1)
          eliminate(down_[c][0].first, c), done = true;
      }
      if (!done && !generalStep()) break;
    }
  }

  Bases bases() {
    Bases out;
    for (int d = 0; d < 4; ++d) out.remaining[d] = torsionCells_[d];
    std::vector<Generator> gens = torsion_;
    for (int c = 0; c < cx_.size(); ++c)
      if (alive_[c]) {
        out.remaining[cx_.dim[c]]++;
        gens.push_back(Generator{cx_.dim[c], 1, {}});
        gens.back().chain.push_back({c, 1});
      }
    std::stable_sort(gens.begin(), gens.end(),
                     [](const Generator& a, const Generator& b) { return a.dim < b.dim; });
    for (Generator& g : gens) {
      g.chain = expand(g.chain.front().first);
      out.generators.push_back(std::move(g));
    }
    return out;
  }

 private:
  void touch(int c) { queue_.push_back(c), coqueue_.push_back(c); }

  // down[c][f] += v (and up[f][c]).
  void add(int c, int f, long long v) {
    if (v == 0) return;
    long long* d = find(down_[c], f);
    if (!d) {
      down_[c].push_back({f, v});
      up_[f].push_back({c, v});
    } else if ((*d += v) == 0) {
      erase(down_[c], f);
      erase(up_[f], c);
    } else {
      *find(up_[f], c) = *d;
    }
    touch(c), touch(f);
  }

  void remove(int c) {
    for (const Entry& e : down_[c]) erase(up_[e.first], c), touch(e.first);
    for (const Entry& e : up_[c]) erase(down_[e.first], c), touch(e.first);
    down_[c].clear(), up_[c].clear();
    alive_[c] = 0;
  }

  // Eliminates a (a face of b with coefficient +-1) and b: every other coface c of a
  // becomes c - (lambda / eps) b, which takes a out of its boundary.
  void eliminate(int a, int b) {
    const long long eps = *find(down_[b], a);
    const Row cofaces = up_[a];
    const Row faces = down_[b];
    for (const auto& [c, lambda] : cofaces) {
      if (c == b) continue;
      const long long w = -lambda * eps;
      for (const auto& [f, mu] : faces) add(c, f, w * mu);
      events_.push_back({c, b, w});
    }
    remove(b);
    remove(a);
  }

  // x := x + t y (cells of one dimension): a change of basis.
  void combine(int x, int y, long long t) {
    const Row faces = down_[y];
    for (const auto& [f, mu] : faces) add(x, f, t * mu);
    const Row cofaces = up_[x];
    for (const auto& [e, nu] : cofaces) add(e, y, -t * nu);
    events_.push_back({x, y, t});
  }

  // With no free face or coreduction left: the +-1 pair of least fill-in is eliminated;
  // without any, the smallest coefficient is brought down by changes of basis (Euclid's
  // algorithm on its row and column) until it is +-1 or alone (a torsion generator).
  bool generalStep() {
    std::vector<int> live;
    for (int c : aliveList()) live.push_back(c);
    long long bestCost = -1;
    std::vector<std::pair<int, int>> best;  // every pair of the least cost, one scan
    long long minAbs = 0;
    int ma = -1, mb = -1;
    for (int b : live)
      for (const auto& [a, e] : down_[b]) {
        const long long m = std::llabs(e);
        if (m == 1) {
          const long long cost = (long long)(up_[a].size() - 1) * (long long)(down_[b].size() - 1);
          if (bestCost < 0 || cost < bestCost) bestCost = cost, best.clear();
          if (cost == bestCost) best.push_back({a, b});
        } else if (minAbs == 0 || m < minAbs) {
          minAbs = m, ma = a, mb = b;
        }
      }
    if (!best.empty()) {
      for (const auto& [a, b] : best) {
        const long long* e = alive_[a] && alive_[b] ? find(down_[b], a) : nullptr;
        if (e && std::llabs(*e) == 1) eliminate(a, b);
      }
      return true;
    }
    if (ma < 0) return false;
    const long long p = *find(down_[mb], ma);
    for (const auto& [a2, q] : Row(down_[mb]))
      if (a2 != ma && q != 0) {
        combine(ma, a2, q / p);  // the coefficient of a2 in mb becomes q mod p
        return true;
      }
    for (const auto& [b2, q] : Row(up_[ma]))
      if (b2 != mb && q != 0) {
        combine(b2, mb, -(q / p));
        return true;
      }
    // ma is alone in mb's boundary and mb alone above ma: Z/|p|, generated by ma.
    Generator g{cx_.dim[ma], std::llabs(p), {}};
    g.chain.push_back({ma, 1});
    torsion_.push_back(std::move(g));  // expanded with the free ones at the end
    torsionCells_[cx_.dim[ma]]++, torsionCells_[cx_.dim[mb]]++;
    remove(mb);
    remove(ma);
    return true;
  }

  std::vector<int>& aliveList() {
    if (aliveCache_.empty() && !cacheBuilt_) {
      for (int c = 0; c < cx_.size(); ++c)
        if (alive_[c]) aliveCache_.push_back(c);
      cacheBuilt_ = true;
    }
    aliveCache_.erase(std::remove_if(aliveCache_.begin(), aliveCache_.end(),
                                     [this](int c) { return !alive_[c]; }),
                      aliveCache_.end());
    return aliveCache_;
  }

  // The chain of original cells that cell g stands for: the recorded events replayed
  // from the last to the first.
  std::vector<Entry> expand(int g) {
    std::vector<long long>& coef = scratch_;
    coef.assign(cx_.size(), 0);
    coef[g] = 1;
    for (auto it = events_.rbegin(); it != events_.rend(); ++it)
      if (coef[it->c] != 0) coef[it->b] += coef[it->c] * it->w;
    std::vector<Entry> chain;
    for (int c = 0; c < cx_.size(); ++c)
      if (coef[c] != 0) chain.push_back({c, coef[c]});
    return chain;
  }

  const CellComplex& cx_;
  std::vector<Row> down_, up_;
  std::vector<char> alive_;
  std::deque<int> queue_, coqueue_;
  std::vector<Event> events_;
  std::vector<Generator> torsion_;
  int torsionCells_[4] = {0, 0, 0, 0};  // the cells of the torsion pairs, per dimension
  std::vector<int> aliveCache_;
  bool cacheBuilt_ = false;
  std::vector<long long> scratch_;
};

}  // namespace

Bases computeBases(const CellComplex& cx, bool dual) {
  Reducer r(cx, dual);
  r.run();
  Bases b = r.bases();
  shortenChains(cx, dual, b.generators);
  shortenBasis(b.generators, cx.measure);
  shortenChains(cx, dual, b.generators);
  return b;
}

}  // namespace geovm::mesh::homology
