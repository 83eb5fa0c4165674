// A kernel view over two kernels: one geo::Kernel whose entities are those of both (the
// built-in model's and the OpenCASCADE kernel's), as Gmsh's GModel holds the entities
// of both its internal models. Each query about entity (dim, tag) goes to the kernel
// that holds it, the first one when both do (Gmsh's model keeps the entity added
// first); lists (tags, mesh points, names) are merged in ascending tag order. The
// meshing drivers read a mixed model through it as they read one kernel: a built-in
// volume bounded by OpenCASCADE faces, transfinite built-in attributes on imported
// faces, both kernels' curves and surfaces in one pass of each driver.
//
// The view refers to the kernels; they must outlive it and it sees their changes.
#pragma once
#include "geometry/kernel.h"

namespace geovm::geo {

class KernelView : public Kernel {
 public:
  KernelView(Kernel& first, Kernel& second) : a_(first), b_(second) {}

  std::string kernelName() const override;
  std::vector<int> entityTags(int dim) const override;
  bool hasEntity(int dim, int tag) const override;
  int maxEntityTag(int dim) const override;
  Vec3 pointPosition(int tag) const override { return at(0, tag).pointPosition(tag); }
  double pointSize(int tag) const override { return at(0, tag).pointSize(tag); }
  std::vector<MeshPoint> meshPoints() const override;
  std::pair<int, int> curveEndPoints(int signedCurve) const override {
    return at(1, signedCurve).curveEndPoints(signedCurve);
  }
  std::vector<std::vector<int>> surfaceWires(int surface) const override {
    return at(2, surface).surfaceWires(surface);
  }
  std::vector<std::vector<int>> volumeShells(int volume) const override {
    return at(3, volume).volumeShells(volume);
  }
  std::vector<DimTag> internalEntities(int dim, int tag) const override {
    return at(dim, tag).internalEntities(dim, tag);
  }
  std::vector<std::pair<DimTag, std::string>> entityNames() const override;
  const ExtrusionInfo* extrusion(int dim, int tag) const override {
    return at(dim, tag).extrusion(dim, tag);
  }
  bool boundaryLayerEntity(int dim, int tag) const override {
    return at(dim, tag).boundaryLayerEntity(dim, tag);
  }
  void beforeMeshing() override { a_.beforeMeshing(), b_.beforeMeshing(); }
  void setPointPosition(int tag, const Vec3& x) override;
  CurveForm curveForm(int curve) const override { return at(1, curve).curveForm(curve); }
  double conicAngle(int curve) const override { return at(1, curve).conicAngle(curve); }
  bool curvePassesThroughEnds(int curve) const override {
    return at(1, curve).curvePassesThroughEnds(curve);
  }
  ParamRange curveRange(int curve) const override { return at(1, curve).curveRange(curve); }
  std::unique_ptr<CurveShape> curveShape(int signedCurve) const override {
    return at(1, signedCurve).curveShape(signedCurve);
  }
  std::unique_ptr<SurfaceShape> surfaceShape(int surface) const override {
    return at(2, surface).surfaceShape(surface);
  }
  SurfaceForm surfaceForm(int surface) const override {
    return at(2, surface).surfaceForm(surface);
  }
  std::string curveTypeName(int curve) const override { return at(1, curve).curveTypeName(curve); }
  std::string surfaceTypeName(int surface) const override {
    return at(2, surface).surfaceTypeName(surface);
  }
  bool meshedInOwnParameters(int surface) const override {
    return at(2, surface).meshedInOwnParameters(surface);
  }
  // The holding kernel's box; for a surface or volume of the first kernel, the union of
  // its boundary's boxes through the view (as Gmsh's GFace and GRegion::bounds), since
  // the other kernel's entities may bound it (a built-in volume on OpenCASCADE faces).
  BoundingBox entityBox(int dim, int tag) const override;
  // The union of both kernels' model boxes.
  BoundingBox modelBox() const override;
  // The surface's kernel maps the curve (one of either kernel) on it.
  Eigen::Vector2d curveParamOnSurface(int surface, int signedCurve, double t,
                                      int side) const override;

 private:
  // The kernel that holds (dim, |tag|): the first when both do; the first also when
  // neither does (its error names the entity).
  const Kernel& at(int dim, int tag) const;

  Kernel& a_;
  Kernel& b_;
};

}  // namespace geovm::geo
