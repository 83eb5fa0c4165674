// The OpenCASCADE kernel's executable side (kernel.h): the module libgeovm_occ.so, which
// holds the engine (engine.h) and links OCCT, is loaded with dlopen on the first call
// that needs it, from the executable's folder or ../lib/geovm (an install), so that
// scripts without OpenCASCADE never pay for OCCT's libraries (about 0.05 s of loading,
// relocating and mapping per run). Until then the queries answer as an empty kernel.
#include "geometry/occ/kernel.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <climits>
#include <string>

#include "common/source_loc.h"
#include "geometry/occ/engine.h"

namespace geovm::geo::occ {

namespace {

// The folder of the running executable ("" if /proc/self/exe cannot be read).
std::string executableDir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string path(buf, static_cast<size_t>(n));
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

// Loads the module and makes an engine; a ScriptError saying why not.
std::unique_ptr<Engine> loadEngine() {
  const std::string dir = executableDir();
  const std::string candidates[] = {dir + "/libgeovm_occ.so",
                                    dir + "/../lib/geovm/libgeovm_occ.so"};
  std::string why;
  for (const std::string& path : candidates) {
    if (access(path.c_str(), F_OK) != 0) continue;
    // RTLD_NODELETE: OCCT's static data stays mapped until the process exits.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!handle) {
      why = dlerror();
      break;
    }
    auto make = reinterpret_cast<NewEngineFn>(dlsym(handle, kNewEngineSymbol));
    if (!make) {
      why = fmt::format("{}: no symbol {}", path, kNewEngineSymbol);
      break;
    }
    return std::unique_ptr<Engine>(make());
  }
  if (why.empty())
    why = fmt::format("no libgeovm_occ.so beside {} or in {}/../lib/geovm", dir, dir);
  throw ScriptError("the OpenCASCADE kernel could not be loaded (" + why + ")");
}

}  // namespace

Kernel::Kernel() = default;
Kernel::~Kernel() = default;

Engine& Kernel::engine() const {
  if (!engine_) engine_ = loadEngine();
  return *engine_;
}

// ---- the kernel's commands and queries, forwarded -----------------------------------

int Kernel::maxTag(int dim) const { return engine_ ? engine_->maxTag(dim) : 0; }
void Kernel::setMaxTag(int dim, int tag) { engine().setMaxTag(dim, tag); }
bool Kernel::has(int dim, int tag) const { return engine_ && engine_->has(dim, tag); }
std::vector<int> Kernel::tags(int dim) const {
  return engine_ ? engine_->tags(dim) : std::vector<int>{};
}
bool Kernel::empty() const { return !engine_ || engine_->empty(); }
void Kernel::clear() {
  if (engine_) engine_->clear();
}
int Kernel::addPoint(int tag, const Vec3& x, double meshSize) {
  return engine().addPoint(tag, x, meshSize);
}
int Kernel::addLine(int tag, const std::vector<int>& points) {
  return engine().addLine(tag, points);
}
int Kernel::addCircleArc(int tag, int start, int center, int end) {
  return engine().addCircleArc(tag, start, center, end);
}
int Kernel::addCircle(int tag, const Vec3& c, double r, double a1, double a2) {
  return engine().addCircle(tag, c, r, a1, a2);
}
int Kernel::addEllipseArc(int tag, int start, int center, int major, int end, Log& log) {
  return engine().addEllipseArc(tag, start, center, major, end, log);
}
int Kernel::addEllipse(int tag, const Vec3& c, double rx, double ry, double a1, double a2) {
  return engine().addEllipse(tag, c, rx, ry, a1, a2);
}
int Kernel::addSpline(int tag, const std::vector<int>& points, const OccSettings& s) {
  return engine().addSpline(tag, points, s);
}
int Kernel::addBezier(int tag, const std::vector<int>& points) {
  return engine().addBezier(tag, points);
}
int Kernel::addBSpline(int tag, const std::vector<int>& points, const OccSettings& s) {
  return engine().addBSpline(tag, points, s);
}
int Kernel::addBSpline(int tag, const std::vector<int>& points, int degree,
                       const std::vector<double>& weights, const std::vector<double>& knots,
                       const std::vector<int>& mults, const OccSettings& s) {
  return engine().addBSpline(tag, points, degree, weights, knots, mults, s);
}
int Kernel::addWire(int tag, const std::vector<int>& curves, bool closed) {
  return engine().addWire(tag, curves, closed);
}
int Kernel::addPlaneSurface(int tag, const std::vector<int>& wires, const OccSettings& s) {
  return engine().addPlaneSurface(tag, wires, s);
}
int Kernel::addSurfaceFilling(int tag, int wire, const std::vector<int>& points,
                              const OccSettings& s) {
  return engine().addSurfaceFilling(tag, wire, points, s);
}
int Kernel::addCurvesFilling(int tag, int wire, bool bezier, const OccSettings& s) {
  return engine().addCurvesFilling(tag, wire, bezier, s);
}
int Kernel::addRectangle(int tag, const Vec3& p, double dx, double dy, double roundedRadius) {
  return engine().addRectangle(tag, p, dx, dy, roundedRadius);
}
int Kernel::addDisk(int tag, const Vec3& c, double rx, double ry) {
  return engine().addDisk(tag, c, rx, ry);
}
int Kernel::addSurfaceLoop(int tag, const std::vector<int>& surfaces, bool sewing,
                           const OccSettings& s, Log& log) {
  return engine().addSurfaceLoop(tag, surfaces, sewing, s, log);
}
int Kernel::addVolume(int tag, const std::vector<int>& shells, const OccSettings& s) {
  return engine().addVolume(tag, shells, s);
}
int Kernel::addBox(int tag, const Vec3& p, const Vec3& d) { return engine().addBox(tag, p, d); }
int Kernel::addSphere(int tag, const Vec3& c, double r, double a1, double a2, double a3) {
  return engine().addSphere(tag, c, r, a1, a2, a3);
}
int Kernel::addCylinder(int tag, const Vec3& p, const Vec3& d, double r, double angle) {
  return engine().addCylinder(tag, p, d, r, angle);
}
int Kernel::addTorus(int tag, const Vec3& c, double r1, double r2, double angle) {
  return engine().addTorus(tag, c, r1, r2, angle);
}
int Kernel::addCone(int tag, const Vec3& p, const Vec3& d, double r1, double r2, double angle) {
  return engine().addCone(tag, p, d, r1, r2, angle);
}
int Kernel::addWedge(int tag, const Vec3& p, const Vec3& d, double ltx) {
  return engine().addWedge(tag, p, d, ltx);
}
std::vector<DimTag> Kernel::addThruSections(int tag, const std::vector<int>& wires, bool solid,
                                            bool ruled, const OccSettings& s) {
  return engine().addThruSections(tag, wires, solid, ruled, s);
}
std::vector<DimTag> Kernel::booleanOp(BooleanOp op, int tag, const std::vector<DimTag>& objects,
                                      const std::vector<DimTag>& tools, bool removeObject,
                                      bool removeTool, const OccSettings& s, Log& log) {
  return engine().booleanOp(op, tag, objects, tools, removeObject, removeTool, s, log);
}
void Kernel::translate(const std::vector<DimTag>& ents, const Vec3& t) {
  engine().translate(ents, t);
}
void Kernel::rotate(const std::vector<DimTag>& ents, const Vec3& p, const Vec3& axis,
                    double angle) {
  engine().rotate(ents, p, axis, angle);
}
void Kernel::affine(const std::vector<DimTag>& ents, const AffineMap& m) {
  engine().affine(ents, m);
}
std::vector<DimTag> Kernel::copy(const std::vector<DimTag>& ents) { return engine().copy(ents); }
std::vector<DimTag> Kernel::extrude(const std::vector<DimTag>& ents, const Vec3& t,
                                    const OccSettings& s, const ExtrudeLayers* layers) {
  return engine().extrude(ents, t, s, layers);
}
std::vector<DimTag> Kernel::revolve(const std::vector<DimTag>& ents, const Vec3& p,
                                    const Vec3& axis, double angle, const OccSettings& s,
                                    const ExtrudeLayers* layers) {
  return engine().revolve(ents, p, axis, angle, s, layers);
}
std::vector<DimTag> Kernel::pipe(const std::vector<DimTag>& ents, int wire, const OccSettings& s) {
  return engine().pipe(ents, wire, s);
}
std::vector<DimTag> Kernel::thickSolid(int tag, int solid, const std::vector<int>& excluded,
                                       double offset, const OccSettings& s) {
  return engine().thickSolid(tag, solid, excluded, offset, s);
}
std::vector<DimTag> Kernel::fillet(const std::vector<int>& volumes, const std::vector<int>& curves,
                                   const std::vector<double>& radii, bool removeVolume,
                                   const OccSettings& s) {
  return engine().fillet(volumes, curves, radii, removeVolume, s);
}
std::vector<DimTag> Kernel::chamfer(const std::vector<int>& volumes, const std::vector<int>& curves,
                                    const std::vector<int>& surfaces,
                                    const std::vector<double>& distances, bool removeVolume,
                                    const OccSettings& s) {
  return engine().chamfer(volumes, curves, surfaces, distances, removeVolume, s);
}
void Kernel::remove(const std::vector<DimTag>& ents, bool recursive) {
  engine().remove(ents, recursive);
}
void Kernel::removeAllDuplicates(const OccSettings& s, Log& log) {
  engine().removeAllDuplicates(s, log);
}
std::vector<DimTag> Kernel::healShapes(const OccSettings& s, Log& log) {
  return engine().healShapes(s, log);
}
std::vector<int> Kernel::setMeshSize(const std::vector<int>& points, double lc) {
  return engine_ ? engine_->setMeshSize(points, lc) : points;  // none is this kernel's
}
std::vector<DimTag> Kernel::importShapes(const std::string& path, bool highestDimOnly,
                                         const OccSettings& s, Log& log) {
  return engine().importShapes(path, highestDimOnly, s, log);
}
void Kernel::exportShapes(const std::string& path) const { engine().exportShapes(path); }
void Kernel::synchronize() {
  if (engine_) engine_->synchronize();
}
std::vector<DimTag> Kernel::boundary(const std::vector<DimTag>& ents, bool combined, bool oriented,
                                     bool recursive) const {
  return engine().boundary(ents, combined, oriented, recursive);
}
BoundingBox Kernel::boundingBox(int dim, int tag) const { return engine().boundingBox(dim, tag); }
BoundingBox Kernel::stlBoundingBox(int dim, int tag, double linear, double angular,
                                   bool triangulate) const {
  return engine().stlBoundingBox(dim, tag, linear, angular, triangulate);
}
double Kernel::mass(int dim, int tag) const { return engine().mass(dim, tag); }
Vec3 Kernel::centerOfMass(int dim, int tag) const { return engine().centerOfMass(dim, tag); }
Vec3 Kernel::point(int tag) const { return engine().point(tag); }
std::vector<OccEntity> Kernel::entities() const {
  return engine_ ? engine_->entities() : std::vector<OccEntity>{};
}
const std::vector<std::pair<DimTag, std::string>>& Kernel::names() const {
  return engine_ ? engine_->names() : noNames_;
}

// ---- geo::Kernel ----------------------------------------------------------------------

double Kernel::pointSize(int tag) const { return engine().pointSize(tag); }
std::pair<int, int> Kernel::curveEndPoints(int signedCurve) const {
  return engine().curveEndPoints(signedCurve);
}
std::vector<std::vector<int>> Kernel::surfaceWires(int surface) const {
  return engine().surfaceWires(surface);
}
std::vector<std::vector<int>> Kernel::volumeShells(int volume) const {
  return engine().volumeShells(volume);
}
std::vector<DimTag> Kernel::internalEntities(int dim, int tag) const {
  return engine_ ? engine_->internalEntities(dim, tag) : std::vector<DimTag>{};
}
CurveForm Kernel::curveForm(int curve) const { return engine().curveForm(curve); }
std::string Kernel::curveTypeName(int curve) const { return engine().curveTypeName(curve); }
std::string Kernel::surfaceTypeName(int surface) const { return engine().surfaceTypeName(surface); }
ParamRange Kernel::curveRange(int curve) const { return engine().curveRange(curve); }
Eigen::Vector2d Kernel::curveParamOnSurface(int surface, int signedCurve, double t,
                                            int side) const {
  return engine().curveParamOnSurface(surface, signedCurve, t, side);
}
std::unique_ptr<CurveShape> Kernel::curveShape(int signedCurve) const {
  return engine().curveShape(signedCurve);
}
std::unique_ptr<SurfaceShape> Kernel::surfaceShape(int surface) const {
  return engine().surfaceShape(surface);
}
const ExtrusionInfo* Kernel::extrusion(int dim, int tag) const {
  return engine_ ? engine_->extrusion(dim, tag) : nullptr;
}

}  // namespace geovm::geo::occ
