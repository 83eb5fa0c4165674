// Model::synchronize (see model.h): the points of Gmsh's second model. When Gmsh
// brings it up to date, it first takes away the entities its kernel no longer has
// (points first: a point only if no curve is listed on it; then curves: a curve only
// if no surface lists it, taking it off its points' lists), then re-points the
// entities it keeps (a curve moves from its old points' lists to the new ones; a
// surface lists its new curves) and adds the new ones.
#include <cstdlib>

#include "geometry/model.h"

namespace geovm::geo {

void Model::synchronize() {
  // 1. Points gone from the kernel: kept while a curve is listed on them.
  std::map<int, Point> next;
  for (auto& [t, p] : gmshPoints_) {
    if (points_.count(t)) continue;
    auto it = gmshPointCurves_.find(t);
    if (it != gmshPointCurves_.end() && !it->second.empty())
      next.emplace(t, p);
    else
      gmshPointCurves_.erase(t);
  }
  // 2. Curves gone from the kernel: kept while a surface lists them.
  std::set<int> listed;
  for (const auto& [t, cs] : gmshSurfaceCurves_) listed.insert(cs.begin(), cs.end());
  for (auto it = gmshCurveEnds_.begin(); it != gmshCurveEnds_.end();) {
    if (curves_.count(it->first) || listed.count(it->first)) {
      ++it;
      continue;
    }
    gmshPointCurves_[it->second.first].erase(it->first);
    gmshPointCurves_[it->second.second].erase(it->first);
    it = gmshCurveEnds_.erase(it);
  }
  // 3. The kernel's curves and surfaces, re-pointed or new.
  for (const auto& [t, c] : curves_) {
    auto [it, added] = gmshCurveEnds_.try_emplace(t, c.beg, c.end);
    if (!added && it->second != std::make_pair(c.beg, c.end)) {
      gmshPointCurves_[it->second.first].erase(t);
      gmshPointCurves_[it->second.second].erase(t);
      it->second = {c.beg, c.end};
    }
    gmshPointCurves_[c.beg].insert(t);
    gmshPointCurves_[c.end].insert(t);
  }
  gmshSurfaceCurves_.clear();
  for (const auto& [t, s] : surfaces_)
    for (int c : s.curves) gmshSurfaceCurves_[t].insert(std::abs(c));
  // 4. The points: the kernel's, and the kept ones it no longer has.
  stale_ = next;
  for (const auto& [t, p] : points_) next[t] = p;
  gmshPoints_ = std::move(next);
}

}  // namespace geovm::geo
