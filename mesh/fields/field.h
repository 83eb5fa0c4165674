// Mesh size fields (manual §1.2.2 and §2.3.1): the field types with Gmsh's option names
// and defaults (field_options.cpp), the definitions scripts build (`Field[n] = Type;`,
// `Field[n].Option = value;`), and FieldSet, the definitions compiled for evaluation:
// references between fields resolved to pointers, MathEval expressions compiled to
// bytecode, the sample points of Distance fields in k-d trees. Evaluating a FieldSet is
// const and allocates nothing: any number of threads may evaluate it at once.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// Gmsh's MAX_LC: the value of a field that imposes nothing.
inline constexpr double kNoSize = 1e22;

// --- Field types and their options.

enum class FieldOptionType { Integer, Number, Boolean, List, NumberList, String, Path };

struct FieldOptionSpec {
  const char* name;
  FieldOptionType type;
  double number = 0;                // default of numeric options
  const char* text = "";            // default of string options
  const char* canonical = nullptr;  // a deprecated spelling: the option it stands for
  bool modelDelta = false;          // the default is the model size / 1e4 (finite differences)
};

struct FieldTypeSpec {
  const char* name;
  std::span<const FieldOptionSpec> options;
  // Why the type cannot be evaluated (nullptr: it can).
  const char* unsupported = nullptr;
};

// The type named `name` (exact spelling), or nullptr.
const FieldTypeSpec* findFieldType(std::string_view name);
// "Ball, Box, ..." for error messages.
std::string fieldTypeNames();

// --- Definitions.

using FieldValue = std::variant<double, std::vector<double>, std::string>;

struct FieldDefinition {
  const FieldTypeSpec* type = nullptr;
  std::map<std::string, FieldValue> options;  // set options only, by canonical name

  // Sets option `name` (canonical or deprecated spelling). Throws ScriptError naming the
  // valid options for an unknown one, and for a value of the wrong kind (a string for a
  // number, ...). A one-element list is accepted for a number and a number for a list.
  void set(std::string_view name, const FieldValue& value, int tag);
  // The option's current value (its default when unset), for `op=` assignments.
  FieldValue get(std::string_view name, int tag) const;
};

using FieldDefinitions = std::map<int, FieldDefinition>;

// --- Evaluation.

// The model entity being meshed (dim -1: unknown), for the fields that depend on it
// (Restrict, Constant, Extend).
struct FieldEntity {
  int dim = -1;
  int tag = 0;
};

class FieldNode;

// A post-processing view as the PostView field reads it (implemented in post/): the
// scalar value at a point, interpolated in the element containing it; false when no
// element contains it. Const and thread-safe.
class ViewSampler {
 public:
  virtual ~ViewSampler() = default;
  virtual bool value(double x, double y, double z, double& v) const = 0;
  // True for a view of tensors only (a metric), which gives no scalar value.
  virtual bool tensorOnly() const { return false; }
  // True when the view has tensor elements: the PostView field is then anisotropic.
  virtual bool hasTensors() const { return false; }
  // Vector elements (boundary layers extruded along a view's vectors): whether the view
  // has some, and the vector interpolated at a point (false outside them).
  virtual bool hasVectors() const { return false; }
  virtual bool hasScalars() const { return true; }
  virtual bool vector(double, double, double, double[3]) const { return false; }
  // The 3x3 tensor (row by row) interpolated at a point; false when no tensor element
  // contains it.
  virtual bool tensor(double, double, double, double[9]) const { return false; }
};
// The sampler of view `index` (or of the view of tag `tag` when tag >= 0); nullptr with
// `error` set when there is none.
using ViewSamplers =
    std::function<std::shared_ptr<const ViewSampler>(int index, int tag, std::string& error)>;

// What compiling fields may use: the geometry (points, curves, surfaces, topology) of
// the kernel (the view over both kernels for a model with OpenCASCADE entities,
// geometry/kernel_view.h) and the attributes of its entities (embedded ones), the mesh as it is
// (curve nodes for Distance, boundary elements for Extend), the model size (Gmsh's
// default finite-difference steps) and the log for warnings.
struct FieldContext {
  const geo::Kernel& kernel;
  const geo::MeshAttributes& attrs;
  const Mesh& mesh;
  double modelSize = 1.0;
  Log& log;
  double meshSizeFactor = 1.0;  // Mesh.MeshSizeFactor (Extend unscales boundary sizes)
  bool warnings = true;         // false: compile quietly (the same fields compiled again)
  ViewSamplers views{};         // the session's views (PostView fields); empty: none

  void warn(const std::string& msg) const {
    if (warnings) log.warning(msg);
  }
};

// The intersection of two metrics {m11, m22, m33, m12, m13, m23} (Gmsh's): in the basis
// where a is the identity and b is diagonal, the larger of the two on each axis.
void intersectMetrics(const double a[6], const double b[6], double out[6]);

class FieldSet {
 public:
  FieldSet();
  ~FieldSet();
  FieldSet(FieldSet&&) noexcept;
  FieldSet& operator=(FieldSet&&) noexcept;

  // Compiles every definition. Throws ScriptError for what cannot be evaluated (an
  // invalid MathEval expression, a cycle of fields, a type not implemented), and logs
  // Gmsh's warnings (unknown field, point or curve tags).
  // With `roots`, only those fields and the fields they read are compiled.
  static FieldSet compile(const FieldDefinitions& defs, const FieldContext& ctx,
                          const std::vector<int>* roots = nullptr);

  bool has(int tag) const;
  // Field `tag`'s (isotropic) value at (x, y, z); kNoSize for an unknown tag.
  double value(int tag, double x, double y, double z, const FieldEntity& e = {}) const;
  // Field `tag`'s metric at (x, y, z): m = {m11, m22, m33, m12, m13, m23} (an isotropic
  // field of value h gives I / h^2).
  void metric(int tag, double x, double y, double z, double m[6], const FieldEntity& e = {}) const;
  // False when field `tag` gives a metric of its own (MathEvalAniso, a PostView field of
  // tensors, ...); true for an unknown tag.
  bool isotropic(int tag) const;

 private:
  std::vector<std::unique_ptr<FieldNode>> nodes_;
  std::map<int, const FieldNode*> byTag_;
};

}  // namespace geovm::mesh
