// Model::synchronize (see model.h), Gmsh's model synchronisation of deleted points:
// the points of Gmsh's second model. When Gmsh brings it up to date, it first takes
// away the entities its kernel no longer has (points first: a point only if no curve
// is listed on it; then curves: a curve only
// if no surface lists it, taking it off its points' lists), then re-points the
// entities it keeps (a curve moves from its old points' lists to the new ones; a
// surface lists its new curves) and adds the new ones. Only points that are listed
// on a curve can stay, so the candidates are the points deleted since the last
// synchronisation and those already kept.
#include <algorithm>
#include <cstdlib>

#include "geometry/model.h"

namespace geovm::geo {

void Model::synchronize() {
  // 1. Points gone from the kernel: kept while a curve is listed on them.
  std::map<int, Point> kept;
  for (auto* from : {&stale_, &deletedPoints_})
    for (auto& [t, p] : *from) {
      if (points_.count(t)) continue;  // made again with the same tag
      auto it = gmshPointCurves_.find(t);
      if (it != gmshPointCurves_.end() && !it->second.empty())
        kept.insert_or_assign(t, p);
      else if (it != gmshPointCurves_.end())
        gmshPointCurves_.erase(it);
    }
  deletedPoints_.clear();
  stale_ = std::move(kept);
  // 2. Curves gone from the kernel: kept while a surface lists them.
  std::set<int> listed;
  bool gone = false;
  for (const auto& [t, ends] : gmshCurveEnds_) gone = gone || !curves_.count(t);
  if (gone)
    for (const auto& [t, cs] : gmshSurfaceCurves_) listed.insert(cs.begin(), cs.end());
  for (auto it = gmshCurveEnds_.begin(); gone && it != gmshCurveEnds_.end();) {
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
    if (!added) {
      if (it->second == std::make_pair(c.beg, c.end)) continue;
      gmshPointCurves_[it->second.first].erase(t);
      gmshPointCurves_[it->second.second].erase(t);
      it->second = {c.beg, c.end};
    }
    gmshPointCurves_[c.beg].insert(t);
    gmshPointCurves_[c.end].insert(t);
  }
  gmshSurfaceCurves_.clear();
  for (const auto& [t, s] : surfaces_) {
    std::vector<int>& cs = gmshSurfaceCurves_[t];
    for (int c : s.curves) cs.push_back(std::abs(c));
  }
}

}  // namespace geovm::geo
