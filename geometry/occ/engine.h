// The OpenCASCADE kernel's engine: the interface of the implementation that lives in
// the module libgeovm_occ.so (geometry/occ/*.cpp but kernel.cpp), loaded with dlopen
// the first time a script needs the kernel (geometry/occ/kernel.cpp), so that scripts
// without OpenCASCADE never load OCCT's libraries. Every function is pure virtual: the
// executable reaches the module only through this table and the module's one C entry
// point, geovm_occ_new_engine. The functions mean what geo::occ::Kernel's (kernel.h) do.
#pragma once
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "geometry/occ/kernel.h"

namespace geovm::geo::occ {

class Engine : public geo::Kernel {
 public:
  ~Engine() override = default;
  virtual int maxTag(int dim) const = 0;
  virtual void setMaxTag(int dim, int tag) = 0;
  virtual bool has(int dim, int tag) const = 0;
  virtual std::vector<int> tags(int dim) const = 0;
  virtual bool empty() const = 0;
  virtual void clear() = 0;
  virtual int addPoint(int tag, const Vec3& x, double meshSize) = 0;
  virtual int addLine(int tag, const std::vector<int>& points) = 0;
  virtual int addCircleArc(int tag, int start, int center, int end) = 0;
  virtual int addCircle(int tag, const Vec3& c, double r, double a1, double a2) = 0;
  virtual int addEllipseArc(int tag, int start, int center, int major, int end, Log& log) = 0;
  virtual int addEllipse(int tag, const Vec3& c, double rx, double ry, double a1, double a2) = 0;
  virtual int addSpline(int tag, const std::vector<int>& points, const OccSettings& s) = 0;
  virtual int addBezier(int tag, const std::vector<int>& points) = 0;
  virtual int addBSpline(int tag, const std::vector<int>& points, const OccSettings& s) = 0;
  virtual int addBSpline(int tag, const std::vector<int>& points, int degree,
                         const std::vector<double>& weights, const std::vector<double>& knots,
                         const std::vector<int>& mults, const OccSettings& s) = 0;
  virtual int addWire(int tag, const std::vector<int>& curves, bool closed) = 0;
  virtual int addPlaneSurface(int tag, const std::vector<int>& wires, const OccSettings& s) = 0;
  virtual int addSurfaceFilling(int tag, int wire, const std::vector<int>& points,
                                const OccSettings& s) = 0;
  virtual int addCurvesFilling(int tag, int wire, bool bezier, const OccSettings& s) = 0;
  virtual int addRectangle(int tag, const Vec3& p, double dx, double dy, double roundedRadius) = 0;
  virtual int addDisk(int tag, const Vec3& c, double rx, double ry) = 0;
  virtual int addSurfaceLoop(int tag, const std::vector<int>& surfaces, bool sewing,
                             const OccSettings& s, Log& log) = 0;
  virtual int addVolume(int tag, const std::vector<int>& shells, const OccSettings& s) = 0;
  virtual int addBox(int tag, const Vec3& p, const Vec3& d) = 0;
  virtual int addSphere(int tag, const Vec3& c, double r, double a1, double a2, double a3) = 0;
  virtual int addCylinder(int tag, const Vec3& p, const Vec3& d, double r, double angle) = 0;
  virtual int addTorus(int tag, const Vec3& c, double r1, double r2, double angle) = 0;
  virtual int addCone(int tag, const Vec3& p, const Vec3& d, double r1, double r2,
                      double angle) = 0;
  virtual int addWedge(int tag, const Vec3& p, const Vec3& d, double ltx) = 0;
  virtual std::vector<DimTag> addThruSections(int tag, const std::vector<int>& wires, bool solid,
                                              bool ruled, const OccSettings& s) = 0;
  virtual std::vector<DimTag> booleanOp(BooleanOp op, int tag, const std::vector<DimTag>& objects,
                                        const std::vector<DimTag>& tools, bool removeObject,
                                        bool removeTool, const OccSettings& s, Log& log) = 0;
  virtual void translate(const std::vector<DimTag>& ents, const Vec3& t) = 0;
  virtual void rotate(const std::vector<DimTag>& ents, const Vec3& p, const Vec3& axis,
                      double angle) = 0;
  virtual void affine(const std::vector<DimTag>& ents, const AffineMap& m) = 0;
  virtual std::vector<DimTag> copy(const std::vector<DimTag>& ents) = 0;
  virtual std::vector<DimTag> extrude(const std::vector<DimTag>& ents, const Vec3& t,
                                      const OccSettings& s, const ExtrudeLayers* layers) = 0;
  virtual std::vector<DimTag> revolve(const std::vector<DimTag>& ents, const Vec3& p,
                                      const Vec3& axis, double angle, const OccSettings& s,
                                      const ExtrudeLayers* layers) = 0;
  virtual std::vector<DimTag> pipe(const std::vector<DimTag>& ents, int wire,
                                   const OccSettings& s) = 0;
  virtual std::vector<DimTag> thickSolid(int tag, int solid, const std::vector<int>& excluded,
                                         double offset, const OccSettings& s) = 0;
  virtual std::vector<DimTag> fillet(const std::vector<int>& volumes,
                                     const std::vector<int>& curves,
                                     const std::vector<double>& radii, bool removeVolume,
                                     const OccSettings& s) = 0;
  virtual std::vector<DimTag> chamfer(const std::vector<int>& volumes,
                                      const std::vector<int>& curves,
                                      const std::vector<int>& surfaces,
                                      const std::vector<double>& distances, bool removeVolume,
                                      const OccSettings& s) = 0;
  virtual void remove(const std::vector<DimTag>& ents, bool recursive) = 0;
  virtual void removeAllDuplicates(const OccSettings& s, Log& log) = 0;
  virtual std::vector<DimTag> healShapes(const OccSettings& s, Log& log) = 0;
  virtual std::vector<int> setMeshSize(const std::vector<int>& points, double lc) = 0;
  virtual std::vector<DimTag> importShapes(const std::string& path, bool highestDimOnly,
                                           const OccSettings& s, Log& log) = 0;
  virtual void exportShapes(const std::string& path) const = 0;
  virtual void synchronize() = 0;
  virtual std::vector<DimTag> boundary(const std::vector<DimTag>& ents, bool combined,
                                       bool oriented, bool recursive) const = 0;
  virtual BoundingBox boundingBox(int dim, int tag) const = 0;
  virtual BoundingBox stlBoundingBox(int dim, int tag, double linear, double angular,
                                     bool triangulate) const = 0;
  virtual double mass(int dim, int tag) const = 0;
  virtual Vec3 centerOfMass(int dim, int tag) const = 0;
  virtual Vec3 point(int tag) const = 0;
  virtual std::vector<OccEntity> entities() const = 0;
  virtual const std::vector<std::pair<DimTag, std::string>>& names() const = 0;

  // The geo::Kernel answers that the functions above give.
  std::string kernelName() const override { return "OpenCASCADE"; }
  std::vector<int> entityTags(int dim) const override { return tags(dim); }
  bool hasEntity(int dim, int tag) const override { return has(dim, dim ? std::abs(tag) : tag); }
  int maxEntityTag(int dim) const override { return maxTag(dim); }
  Vec3 pointPosition(int tag) const override { return point(tag); }
  std::vector<std::pair<DimTag, std::string>> entityNames() const override { return names(); }
  BoundingBox entityBox(int dim, int tag) const override { return boundingBox(dim, tag); }
};

// The module's entry point: a new, empty engine (the caller owns it).
using NewEngineFn = Engine* (*)();
inline constexpr const char* kNewEngineSymbol = "geovm_occ_new_engine";

}  // namespace geovm::geo::occ
