// The kernel view over two kernels (see kernel_view.h).
#include "geometry/kernel_view.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>

namespace geovm::geo {

const Kernel& KernelView::at(int dim, int tag) const {
  const int t = dim ? std::abs(tag) : tag;
  return a_.hasEntity(dim, t) || !b_.hasEntity(dim, t) ? a_ : b_;
}

std::string KernelView::kernelName() const { return a_.kernelName() + " and " + b_.kernelName(); }

std::vector<int> KernelView::entityTags(int dim) const {
  const std::vector<int> ta = a_.entityTags(dim), tb = b_.entityTags(dim);
  std::vector<int> out;
  std::set_union(ta.begin(), ta.end(), tb.begin(), tb.end(), std::back_inserter(out));
  return out;
}

bool KernelView::hasEntity(int dim, int tag) const {
  return a_.hasEntity(dim, tag) || b_.hasEntity(dim, tag);
}

int KernelView::maxEntityTag(int dim) const {
  return std::max(a_.maxEntityTag(dim), b_.maxEntityTag(dim));
}

// Both kernels' mesh points by ascending tag; a tag both give is the first kernel's.
std::vector<MeshPoint> KernelView::meshPoints() const {
  std::vector<MeshPoint> out = a_.meshPoints();
  std::set<int> seen;
  for (const MeshPoint& p : out) seen.insert(p.tag);
  for (const MeshPoint& p : b_.meshPoints())
    if (!seen.count(p.tag)) out.push_back(p);
  std::stable_sort(out.begin(), out.end(),
                   [](const MeshPoint& x, const MeshPoint& y) { return x.tag < y.tag; });
  return out;
}

std::vector<std::pair<DimTag, std::string>> KernelView::entityNames() const {
  std::vector<std::pair<DimTag, std::string>> out = a_.entityNames();
  for (auto& n : b_.entityNames())
    if (&at(n.first.dim, n.first.tag) == &b_) out.push_back(std::move(n));
  return out;
}

void KernelView::setPointPosition(int tag, const Vec3& x) {
  (a_.hasEntity(0, tag) || !b_.hasEntity(0, tag) ? a_ : b_).setPointPosition(tag, x);
}

BoundingBox KernelView::entityBox(int dim, int tag) const {
  const Kernel& k = at(dim, tag);
  if (dim < 2 || &k == &b_) return k.entityBox(dim, tag);
  BoundingBox box;
  for (const DimTag& d : entityBoundary(*this, {dim, tag}))
    if (hasEntity(d.dim, std::abs(d.tag))) box.add(entityBox(d.dim, std::abs(d.tag)));
  return box;
}

BoundingBox KernelView::modelBox() const {
  BoundingBox box = a_.modelBox();
  box.add(b_.modelBox());
  return box;
}

Eigen::Vector2d KernelView::curveParamOnSurface(int surface, int signedCurve, double t,
                                                int side) const {
  const Kernel& k = at(2, surface);
  if (k.hasEntity(1, signedCurve)) return k.curveParamOnSurface(surface, signedCurve, t, side);
  // a curve of the other kernel on it: its point projected
  return k.surfaceShape(surface)->project(curveShape(signedCurve)->point(t));
}

}  // namespace geovm::geo
