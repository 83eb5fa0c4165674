// The model's geometry as scene primitives (mesh_scene.h): points as squares, curves
// sampled into segments, surfaces as Gmsh's "cross" (the iso-parametric lines through
// the middle of their parameter range).
#include <cmath>

#include "common/source_loc.h"
#include "post/render/mesh_scene.h"

namespace geovm::post::render {
namespace {

void copy3(float* d, const geo::Vec3& p) {
  d[0] = float(p.x()), d[1] = float(p.y()), d[2] = float(p.z());
}

void addPolyline(Scene& sc, const std::vector<geo::Vec3>& pts, uint32_t c, float width) {
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    Seg g;
    copy3(g.p[0], pts[i]), copy3(g.p[1], pts[i + 1]);
    g.c[0] = g.c[1] = c;
    g.width = width;
    sc.segs.push_back(g);
  }
}

}  // namespace

void addGeometry(Scene& scene, const geo::Kernel& k, const GeometryDrawSettings& s) {
  for (int dim = 0; dim <= 3; ++dim)
    for (int tag : k.entityTags(dim)) {
      geo::BoundingBox b = k.entityBox(dim, tag);
      if (!b.empty()) scene.extend(b.min.data()), scene.extend(b.max.data());
    }
  auto hidden = [&](int dim, int tag) { return s.hidden && s.hidden(dim, tag); };
  auto color = [&](int dim, int tag, uint32_t c) {
    uint32_t forced;
    return s.entityColor && s.entityColor(dim, tag, forced) ? forced : c;
  };
  if (s.points)
    for (int tag : k.entityTags(0)) {
      if (hidden(0, tag)) continue;
      Dot d;
      copy3(d.p, k.pointPosition(tag));
      d.c = color(0, tag, s.pointColor);
      d.size = s.pointSize;
      scene.dots.push_back(d);
    }
  const int n = std::max(1, s.curveSamples);
  if (s.curves)
    for (int tag : k.entityTags(1)) {
      if (hidden(1, tag) || k.curveForm(tag) == geo::CurveForm::Degenerate) continue;
      try {
        auto shape = k.curveShape(tag);
        geo::ParamRange r = shape->range();
        const int m = k.curveForm(tag) == geo::CurveForm::Line ? 1 : n;
        std::vector<geo::Vec3> pts;
        for (int i = 0; i <= m; ++i) pts.push_back(shape->point(r.min + (r.max - r.min) * i / m));
        addPolyline(scene, pts, color(1, tag, s.curveColor), s.curveWidth);
      } catch (const ScriptError&) {
        // A curve the kernel cannot evaluate is left out of the picture.
      }
    }
  if (s.surfaces)
    for (int tag : k.entityTags(2)) {
      if (hidden(2, tag)) continue;
      try {
        auto shape = k.surfaceShape(tag);
        geo::ParamRange u = shape->rangeU(), v = shape->rangeV();
        std::vector<geo::Vec3> a, b;
        for (int i = 0; i <= n; ++i) {
          double t = double(i) / n;
          a.push_back(shape->point(u.min + t * (u.max - u.min), 0.5 * (v.min + v.max)));
          b.push_back(shape->point(0.5 * (u.min + u.max), v.min + t * (v.max - v.min)));
        }
        addPolyline(scene, a, color(2, tag, s.surfaceColor), 1);
        addPolyline(scene, b, color(2, tag, s.surfaceColor), 1);
      } catch (const ScriptError&) {
        // As for curves.
      }
    }
}

}  // namespace geovm::post::render
