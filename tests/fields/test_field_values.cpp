// Each size field type's value at chosen points against its formula (Gmsh's), with the
// option checks, the references between fields, and concurrent evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "common/source_loc.h"
#include "geometry/model.h"
#include "mesh/curve_mesher.h"
#include "mesh/fields/field.h"
#include "mesh/model_sync.h"

namespace geovm::mesh {
namespace {

// The unit square [0,1]^2 (points 1-4 with size 0.1, lines 1-4, plane surface 1) and
// field definitions on it.
struct Fields {
  geo::Model model;
  Mesh mesh;
  Log log;
  FieldDefinitions defs;
  std::vector<std::string> warnings;

  Fields() {
    log.setSink([this](std::string_view l, bool) {
      if (l.starts_with("Warning")) warnings.emplace_back(l);
    });
    model.addPoint(1, {0, 0, 0}, 0.1);
    model.addPoint(2, {1, 0, 0}, 0.1);
    model.addPoint(3, {1, 1, 0}, 0.1);
    model.addPoint(4, {0, 1, 0}, 0.1);
    for (int i = 1; i <= 4; ++i) model.addCurve(i, geo::CurveType::Line, {i, i % 4 + 1});
    model.addCurveLoop(1, {1, 2, 3, 4});
    model.addPlaneSurface(1, {1});
    syncEntities(model, model.tables(), mesh);
  }
  FieldDefinition& def(int tag, const char* type) {
    defs[tag] = FieldDefinition{findFieldType(type), {}};
    return defs[tag];
  }
  void set(int tag, const char* name, FieldValue v) { defs.at(tag).set(name, v, tag); }
  FieldSet compile() {
    FieldContext ctx{model, model.attributes(), mesh, std::sqrt(2.0), log};
    return FieldSet::compile(defs, ctx);
  }
};

using List = std::vector<double>;

TEST(FieldValues, Box) {
  Fields f;
  f.def(1, "Box");
  f.set(1, "VIn", 0.1);
  f.set(1, "VOut", 1.0);
  f.set(1, "XMin", 0.2), f.set(1, "XMax", 0.4), f.set(1, "YMin", 0.2), f.set(1, "YMax", 0.4);
  f.set(1, "Thickness", 0.5);
  FieldSet s = f.compile();
  EXPECT_DOUBLE_EQ(s.value(1, 0.3, 0.3, 0), 0.1);                    // inside (z = 0 is in [0, 0])
  EXPECT_DOUBLE_EQ(s.value(1, 0.6, 0.3, 0), 0.1 + 0.2 / 0.5 * 0.9);  // in the layer
  EXPECT_DOUBLE_EQ(s.value(1, 0.7, 0.8, 0), 0.1 + 0.5 / 0.5 * 0.9);  // distance sqrt(.09+.16)
  EXPECT_DOUBLE_EQ(s.value(1, 2, 2, 0), 1.0);
  f.def(2, "Box");  // defaults: VIn = VOut = MAX_LC
  EXPECT_DOUBLE_EQ(f.compile().value(2, 0, 0, 0), kNoSize);
}

TEST(FieldValues, BallCylinderFrustum) {
  Fields f;
  f.def(1, "Ball");
  f.set(1, "VIn", 0.1), f.set(1, "VOut", 0.5), f.set(1, "XCenter", 1.0), f.set(1, "Radius", 0.5);
  f.set(1, "Thickness", 0.2);
  f.def(2, "Cylinder");
  f.set(2, "VIn", 0.1), f.set(2, "VOut", 0.5), f.set(2, "Radius", 0.3), f.set(2, "ZAxis", 2.0);
  f.def(3, "Frustum");  // defaults: P1 = (0,0,1), P2 = origin, radii 0..1, sizes .1 .. 1
  FieldSet s = f.compile();
  EXPECT_DOUBLE_EQ(s.value(1, 1.2, 0, 0), 0.1);
  EXPECT_DOUBLE_EQ(s.value(1, 1.6, 0, 0), 0.1 + 0.1 / 0.2 * 0.4);
  EXPECT_DOUBLE_EQ(s.value(1, 2.0, 0, 0), 0.5);
  EXPECT_DOUBLE_EQ(s.value(2, 0.2, 0, 1.9), 0.1);  // |axial| = 1.9/4 < 1, r = 0.2
  EXPECT_DOUBLE_EQ(s.value(2, 0.2, 0, 4.5), 0.5);  // beyond the axis length
  EXPECT_DOUBLE_EQ(s.value(2, 0.4, 0, 0), 0.5);    // outside the radius
  // Frustum: u = 1 - z along P1 -> P2, v = r (radii 0 -> 1).
  const double v = 0.5;  // at u = 0.75 the sizes are equal along the axis
  EXPECT_NEAR(s.value(3, 0.5, 0, 0.25), (1 - v) * 0.1 + v * 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.value(3, 2, 0, 0.5), kNoSize);  // v > 1
}

TEST(FieldValues, Threshold) {
  Fields f;
  f.def(1, "MathEval");
  f.set(1, "F", std::string("x"));
  f.def(2, "Threshold");
  f.set(2, "InField", 1.0), f.set(2, "SizeMin", 0.1), f.set(2, "SizeMax", 1.0);
  f.set(2, "DistMin", 1.0), f.set(2, "DistMax", 3.0);
  f.def(3, "Threshold");  // legacy spellings, sigmoid, stop at DistMax
  f.set(3, "IField", 1.0), f.set(3, "LcMin", 0.1), f.set(3, "LcMax", 1.0);
  f.set(3, "DistMin", 1.0), f.set(3, "DistMax", 3.0), f.set(3, "Sigmoid", 1.0),
      f.set(3, "StopAtDistMax", 1.0);
  FieldSet s = f.compile();
  EXPECT_DOUBLE_EQ(s.value(2, 0.5, 0, 0), 0.1);
  EXPECT_DOUBLE_EQ(s.value(2, 1.5, 0, 0), 0.1 + 0.25 * 0.9);
  EXPECT_DOUBLE_EQ(s.value(2, 5.0, 0, 0), 1.0);
  const double r = 0.25, sg = std::exp(12 * r - 6) / (1 + std::exp(12 * r - 6));
  EXPECT_DOUBLE_EQ(s.value(3, 1.5, 0, 0), 0.1 * (1 - sg) + 1.0 * sg);
  EXPECT_DOUBLE_EQ(s.value(3, 3.0, 0, 0), kNoSize);
}

TEST(FieldValues, DistanceToPointsCurvesSurfaces) {
  Fields f;
  f.def(1, "Distance");
  f.set(1, "PointsList", List{1});
  f.set(1, "CurvesList", List{2});
  f.set(1, "Sampling", 11.0);  // curve 2 (x = 1): samples y = 0.1 .. 0.9, ends excluded
  f.def(2, "Attractor");       // the legacy type and option names
  f.set(2, "NodesList", List{1});
  f.set(2, "EdgesList", List{2});
  f.set(2, "NNodesByEdge", 11.0);
  f.def(3, "Distance");
  f.set(3, "SurfacesList", List{1});
  f.set(3, "Sampling", 40.0);
  FieldSet s = f.compile();
  for (int t : {1, 2}) {
    EXPECT_DOUBLE_EQ(s.value(t, -0.3, -0.4, 0), 0.5);    // to point 1
    EXPECT_DOUBLE_EQ(s.value(t, 2.0, 0.5, 0), 1.0);      // to the sample (1, 0.5)
    EXPECT_NEAR(s.value(t, 1.0, 1.05, 0), 0.15, 1e-12);  // the end (1, 1) is no sample
    EXPECT_NEAR(s.value(t, 1.3, 0.3, 0.4), 0.5, 1e-12);
  }
  EXPECT_NEAR(s.value(3, 0.5, 0.5, 2.0), 2.0, 0.03);  // above the square
  EXPECT_NEAR(s.value(3, 0.31, 0.77, 0.0), 0.0, 0.03);
  EXPECT_NEAR(s.value(3, 2.0, 0.5, 0.0), 1.0, 0.03);  // beside it: to the edge x = 1
}

TEST(FieldValues, DistanceUsesCurveMeshNodes) {
  Fields f;
  CurveMeshSettings ms;
  meshCurves(f.model, f.model.attributes(), f.mesh, ms,
             f.log);  // size 0.1: nodes every 0.1 on each line
  f.def(1, "Distance");
  f.set(1, "CurvesList", List{1});
  f.set(1, "Sampling", 2.0);  // fewer samples than nodes: the mesh nodes only
  FieldSet s = f.compile();
  EXPECT_NEAR(s.value(1, 0.3, 0.2, 0), 0.2, 1e-9);  // the node (0.3, 0)
  EXPECT_NEAR(s.value(1, 0.35, 0.0, 0), 0.05, 1e-9);
}

TEST(FieldValues, MathEvalMinMaxOfFields) {
  Fields f;
  f.def(4, "Distance");
  f.set(4, "PointsList", List{1});
  f.def(5, "MathEval");
  f.set(5, "F", std::string("F4^3 + 0.0015"));
  f.def(6, "MathEval");
  f.set(6, "F", std::string("cos(4*3.14*x) * sin(4*3.14*y) / 10 + 0.101"));
  f.def(7, "Min");
  f.set(7, "FieldsList", List{5, 6, 7, 99});  // itself and an unknown tag are skipped
  f.def(8, "Max");
  f.set(8, "FieldsList", List{5, 6});
  FieldSet s = f.compile();
  const double x = 0.3, y = 0.4, d = 0.5;
  const double f5 = d * d * d + 0.0015,
               f6 = std::cos(4 * 3.14 * x) * std::sin(4 * 3.14 * y) / 10 + 0.101;
  EXPECT_DOUBLE_EQ(s.value(5, x, y, 0), f5);
  EXPECT_DOUBLE_EQ(s.value(6, x, y, 0), f6);
  EXPECT_DOUBLE_EQ(s.value(7, x, y, 0), std::min(f5, f6));
  EXPECT_DOUBLE_EQ(s.value(8, x, y, 0), std::max(f5, f6));
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_EQ(f.warnings[0], "Warning : Unknown Field 99");
}

TEST(FieldValues, FiniteDifferences) {
  Fields f;
  f.def(1, "MathEval");
  f.set(1, "F", std::string("x*x + 2*y*y"));
  const char* types[] = {"Gradient", "Laplacian", "Mean", "MaxEigenHessian"};
  for (int i = 0; i < 4; ++i) {
    f.def(10 + i, types[i]);
    f.set(10 + i, "InField", 1.0);
    f.set(10 + i, "Delta", 0.01);
  }
  f.set(10, "Kind", 0.0);
  f.def(14, "Gradient");  // the norm; default Delta = model size / 1e4
  f.set(14, "InField", 1.0);
  f.def(2, "MathEval");
  f.set(2, "F", std::string("Sqrt(x*x + y*y)"));
  f.def(15, "Curvature");
  f.set(15, "InField", 2.0), f.set(15, "Delta", 1e-3);
  FieldSet s = f.compile();
  EXPECT_NEAR(s.value(10, 1, 0.5, 0), 2.0, 1e-9);                  // d/dx
  EXPECT_NEAR(s.value(11, 1, 0.5, 0), 6.0, 1e-6);                  // Laplacian 2 + 4
  EXPECT_NEAR(s.value(12, 1, 0.5, 0), 1.5 + 6 * 1e-4 / 7, 1e-12);  // f + (2+4) d^2 / 7
  EXPECT_NEAR(s.value(13, 1, 0.5, 0), 4.0, 1e-6);                  // largest of 2, 4, 0
  EXPECT_NEAR(s.value(14, 1, 0.5, 0), std::hypot(2.0, 2.0), 1e-6);
  EXPECT_NEAR(s.value(15, 2, 0, 0), 0.5, 1e-3);  // div of the unit radial: 1/r
}

TEST(FieldValues, ParamLonLatOctreeMathEvalAniso) {
  Fields f;
  f.def(1, "MathEval");
  f.set(1, "F", std::string("x + 10*y"));
  f.def(2, "Param");
  f.set(2, "InField", 1.0), f.set(2, "FX", std::string("y")), f.set(2, "FY", std::string("x"));
  f.set(2, "FZ", std::string("0"));
  f.def(3, "LonLat");
  f.set(3, "InField", 1.0), f.set(3, "RadiusStereo", 2.0);
  f.def(4, "Octree");
  f.set(4, "InField", 1.0);
  f.def(5, "MathEvalAniso");
  for (const char* m : {"M11", "M22", "M33"}) f.set(5, m, std::string("1/(x*x)"));
  for (const char* m : {"M12", "M13", "M23"}) f.set(5, m, std::string("0"));
  f.def(6, "MinAniso");
  f.set(6, "FieldsList", List{5, 1});
  f.def(7, "IntersectAniso");
  f.set(7, "FieldsList", List{1, 5});
  FieldSet s = f.compile();
  EXPECT_DOUBLE_EQ(s.value(2, 1, 2, 0), 2 + 10 * 1);
  EXPECT_DOUBLE_EQ(s.value(3, 1, 1, 0), M_PI / 4 + 10 * 0);  // (atan2(y, x), asin(z / R))
  EXPECT_DOUBLE_EQ(s.value(3, 0, 1, std::sqrt(2.0)), M_PI / 2 + 10 * M_PI / 4);
  EXPECT_DOUBLE_EQ(s.value(4, 0.3, 0.2, 0), 2.3);
  EXPECT_DOUBLE_EQ(s.value(5, 0.5, 0, 0), 4.0);  // as Gmsh: M11
  double m[6];
  s.metric(5, 0.5, 0, 0, m);
  EXPECT_DOUBLE_EQ(m[1], 4.0);
  // Sizes 0.5 (metric 4) and x + 10 y = 0.8: the intersection keeps the smaller size.
  EXPECT_NEAR(s.value(6, 0.5, 0.03, 0), 0.5, 1e-9);
  EXPECT_NEAR(s.value(7, 0.5, 0.03, 0), 0.5, 1e-9);
  EXPECT_NEAR(s.value(6, 2.0, 0.01, 0), 2.0, 1e-9);  // sizes 2 (metric) and 2.1
}

TEST(FieldValues, RestrictConstantEntities) {
  Fields f;
  f.def(1, "MathEval");
  f.set(1, "F", std::string("0.3"));
  f.def(2, "Restrict");
  f.set(2, "InField", 1.0), f.set(2, "SurfacesList", List{1});
  f.def(3, "Restrict");
  f.set(3, "InField", 1.0), f.set(3, "SurfacesList", List{1}), f.set(3, "IncludeBoundary", 0.0);
  f.def(4, "Constant");
  f.set(4, "VIn", 0.1), f.set(4, "VOut", 0.7), f.set(4, "CurvesList", List{2});
  FieldSet s = f.compile();
  EXPECT_DOUBLE_EQ(s.value(2, 0, 0, 0, {2, 1}), 0.3);
  EXPECT_DOUBLE_EQ(s.value(2, 0, 0, 0, {1, 3}), 0.3);  // its boundary
  EXPECT_DOUBLE_EQ(s.value(2, 0, 0, 0, {2, 7}), kNoSize);
  EXPECT_DOUBLE_EQ(s.value(2, 0, 0, 0), 0.3);  // entity unknown: as Gmsh
  EXPECT_DOUBLE_EQ(s.value(3, 0, 0, 0, {1, 3}), kNoSize);
  EXPECT_DOUBLE_EQ(s.value(4, 0, 0, 0, {1, 2}), 0.1);
  EXPECT_DOUBLE_EQ(s.value(4, 0, 0, 0, {0, 2}), 0.1);  // its end point
  EXPECT_DOUBLE_EQ(s.value(4, 0, 0, 0, {1, 1}), 0.7);
  EXPECT_DOUBLE_EQ(s.value(4, 0, 0, 0), kNoSize);
}

TEST(FieldValues, ExtendBoundarySizes) {
  Fields f;
  CurveMeshSettings ms;
  meshCurves(f.model, f.model.attributes(), f.mesh, ms, f.log);  // 10 segments of 0.1 per side
  f.def(1, "Extend");
  f.set(1, "SurfacesList", List{1});
  f.set(1, "Ratio", 1.2);
  FieldSet s = f.compile();
  // At the centre every side's nearest segment midpoint is at sqrt(0.5^2 + 0.05^2).
  const double d = std::hypot(0.5, 0.05);
  EXPECT_NEAR(s.value(1, 0.5, 0.5, 0, {2, 1}), 0.1 + 0.2 * d, 1e-9);
  EXPECT_DOUBLE_EQ(s.value(1, 0.5, 0.5, 0, {2, 9}), kNoSize);
  f.set(1, "SizeMax", 0.15);
  EXPECT_DOUBLE_EQ(f.compile().value(1, 0.5, 0.5, 0, {2, 1}), 0.15);
}

TEST(FieldValues, StructuredGrid) {
  const std::string path = ::testing::TempDir() + "geovm_structured.txt";
  std::ofstream(path) << "0 0 0\n1 1 1\n2 2 1\n1 2 3 4\n";  // v(i,j): 1 2 / 3 4
  Fields f;
  f.def(1, "Structured");
  f.set(1, "FileName", path);
  f.set(1, "TextFormat", 1.0);
  FieldSet s = f.compile();
  EXPECT_DOUBLE_EQ(s.value(1, 0.5, 0.5, 0), 2.5);
  EXPECT_DOUBLE_EQ(s.value(1, 1, 0.25, 0), 3.25);
  EXPECT_DOUBLE_EQ(s.value(1, 5, 5, 0), 4.0);  // clamped to the grid
  std::remove(path.c_str());
}

TEST(FieldValues, AttractorAnisoCurve) {
  Fields f;
  f.def(1, "AttractorAnisoCurve");
  f.set(1, "CurvesList", List{1});
  f.set(1, "Sampling", 11.0);
  FieldSet s = f.compile();
  EXPECT_NEAR(s.value(1, 0.5, 0.3, 0), 0.3, 1e-12);
  EXPECT_NEAR(s.value(1, 0.5, 0.01, 0), 0.05, 1e-12);  // at least 0.05
  double m[6];
  s.metric(1, 0.5, 0.3, 0, m);  // tangent x: SizeMaxTangent 0.5; normal: 0.05 + 0.45 * 0.5
  EXPECT_NEAR(m[0], 1 / (0.5 * 0.5), 1e-9);
  EXPECT_NEAR(m[1], 1 / (0.275 * 0.275), 1e-9);
}

// BoundaryLayer: h_wall + d (ratio - 1) up to SizeFar, nothing beyond Thickness x Ratio;
// the distance is to the entity's own attractors (a surface: its layer curves and their
// ends; a curve that is no layer curve: its ends in PointsList).
TEST(FieldValues, BoundaryLayerSizeAndMetric) {
  Fields f;
  f.def(1, "BoundaryLayer");
  f.set(1, "CurvesList", List{1});  // y = 0
  f.set(1, "PointsList", List{3});  // (1, 1)
  f.set(1, "Size", 0.01);
  f.set(1, "Ratio", 1.5);
  f.set(1, "Thickness", 0.2);
  f.set(1, "SizeFar", 0.05);
  FieldSet s = f.compile();
  const FieldEntity surface{2, 1}, curve2{1, 2}, curve4{1, 4};
  EXPECT_NEAR(s.value(1, 0.5, 0.04, 0, surface), 0.01 + 0.04 * 0.5, 1e-6);
  EXPECT_NEAR(s.value(1, 0.5, 0.25, 0, surface), 0.05, 1e-12);   // SizeFar
  EXPECT_DOUBLE_EQ(s.value(1, 0.5, 0.35, 0, surface), kNoSize);  // beyond 0.2 x 1.5
  EXPECT_NEAR(s.value(1, 0.98, 0.99, 0, curve2), 0.01 + 0.5 * std::hypot(0.02, 0.01),
              1e-12);                                           // to point 3
  EXPECT_DOUBLE_EQ(s.value(1, 0.5, 0.04, 0, curve4), kNoSize);  // curve 4 ends at 4 and 1
  EXPECT_NEAR(s.value(1, 0.5, 0.04, 0), 0.03, 1e-6);            // no entity: the lists
  double m[6];
  s.metric(1, 0.5, 0.04, 0, m, surface);  // along x: SizeFar; across: 0.03
  EXPECT_NEAR(m[0], 1 / (0.05 * 0.05), 1e-6);
  EXPECT_NEAR(m[1], 1 / (0.03 * 0.03), 1e-2);
  EXPECT_NEAR(m[3], 0, 1e-9);
}

TEST(FieldValues, SelfReferenceAndUnknownInputImposeNothing) {
  Fields f;
  f.def(1, "Threshold");
  f.set(1, "InField", 1.0);
  f.def(2, "Threshold");
  f.set(2, "InField", 9.0);
  FieldSet s = f.compile();
  EXPECT_DOUBLE_EQ(s.value(1, 0, 0, 0), kNoSize);
  EXPECT_DOUBLE_EQ(s.value(2, 0, 0, 0), kNoSize);
  EXPECT_DOUBLE_EQ(s.value(42, 0, 0, 0), kNoSize);
  EXPECT_FALSE(s.has(9));
}

TEST(FieldValues, CompileErrors) {
  auto message = [](Fields& f) {
    try {
      f.compile();
    } catch (const ScriptError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Fields a;
  a.def(1, "MathEval");
  a.set(1, "F", std::string("F2 + 1"));
  a.def(2, "Max");
  a.set(2, "FieldsList", List{1});
  EXPECT_EQ(message(a), "Field 1 depends on itself (through the fields it reads)");
  Fields b;
  b.def(1, "PostView");
  EXPECT_EQ(message(b), "Field 1: no post-processing views");  // none in the context
  Fields d;
  d.def(3, "Gradient");
  d.set(3, "Kind", 5.0);
  EXPECT_NE(message(d).find("Kind is 5"), std::string::npos);
  Fields e;
  e.def(1, "MathEval");  // the default expression "F2 + Sin(z)" reads a missing field
  EXPECT_DOUBLE_EQ(e.compile().value(1, 0, 0, 0), kNoSize);
}

TEST(FieldOptions, CheckedNamesAndKinds) {
  FieldDefinition d{findFieldType("Threshold"), {}};
  EXPECT_EQ(findFieldType("Sphere"), nullptr);
  d.set("LcMin", List{0.2}, 1);  // deprecated name, one-element list
  EXPECT_DOUBLE_EQ(std::get<double>(d.get("SizeMin", 1)), 0.2);
  EXPECT_DOUBLE_EQ(std::get<double>(d.get("SizeMax", 1)), 1.0);  // the default
  EXPECT_DOUBLE_EQ(std::get<double>(d.get("DistMax", 1)), 10.0);
  try {
    d.set("Foo", 1.0, 1);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(
        e.what(),
        "Field 1 of type Threshold has no option 'Foo' (its options: InField, DistMin, DistMax, "
        "SizeMin, SizeMax, Sigmoid, StopAtDistMax)");
  }
  EXPECT_THROW(d.set("SizeMin", std::string("a"), 1), ScriptError);
  EXPECT_THROW(d.set("SizeMin", List{1, 2}, 1), ScriptError);
  FieldDefinition l{findFieldType("Min"), {}};
  l.set("FieldsList", 3.0, 2);  // a number for a list
  EXPECT_EQ(std::get<List>(l.get("FieldsList", 2)), List{3});
  EXPECT_THROW(l.set("FieldsList", std::string("1"), 2), ScriptError);
}

// Evaluation is const and shares nothing mutable: two threads get the serial values.
TEST(FieldValues, ConcurrentEvaluation) {
  Fields f;
  f.def(1, "Distance");
  f.set(1, "CurvesList", List{1, 2, 3, 4});
  f.set(1, "Sampling", 200.0);
  f.def(2, "Threshold");
  f.set(2, "InField", 1.0), f.set(2, "DistMin", 0.1), f.set(2, "DistMax", 0.4),
      f.set(2, "SizeMin", 0.01);
  f.def(3, "MathEval");
  f.set(3, "F", std::string("F2 * (1 + x*y)"));
  FieldSet s = f.compile();
  constexpr int n = 20000;
  std::vector<double> serial(n), a(n), b(n);
  auto fill = [&](std::vector<double>& out) {
    for (int i = 0; i < n; ++i) out[i] = s.value(3, (i % 141) / 140.0, (i / 141) / 141.0, 0);
  };
  fill(serial);
  std::thread ta([&] { fill(a); }), tb([&] { fill(b); });
  ta.join(), tb.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

}  // namespace
}  // namespace geovm::mesh
