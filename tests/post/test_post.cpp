// Tests of post/: list data statistics, the plain-body reader (values, errors with their
// offsets), the parsed writer read back, and combining views. Values are worked out by
// hand from the data (the statistics rules are Gmsh 4.8.4's, checked against gmsh runs
// in tests/lang/views).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "common/huge_pages.h"
#include "post/io/pos_text.h"
#include "post/io/pos_write.h"
#include "post/views/combine.h"
#include "post/views/model_data.h"
#include "post/views/view_sampler.h"

using namespace geovm::post;
using geovm::allocateHugePages;
using geovm::kHugePageSize;

namespace {

ListData read(const std::string& body) {
  ListData d;
  readPlainBody(body, d);
  d.finalize();
  return d;
}

}  // namespace

TEST(ListData, TrianglesAndVectors) {
  ListData d = read("ST(0,0,0, 2,0,0, 0,1,0){1,2,3, 4,5,6}; VP(1,1,5){3,4,0, 0,0,-2};");
  const ElementList& st = d.lists[3 * kTriangle];
  EXPECT_EQ(st.count, 1u);
  EXPECT_EQ(st.nodes, 3);
  EXPECT_EQ(st.stride, 15);
  // Coordinates are stored x of every node, then y, then z.
  EXPECT_DOUBLE_EQ(st.data[1], 2);
  EXPECT_DOUBLE_EQ(st.data[5], 1);
  EXPECT_EQ(d.numTimeSteps, 2);
  EXPECT_DOUBLE_EQ(d.min, 1);
  EXPECT_DOUBLE_EQ(d.max, 6);  // the vector norms are 5 and 2
  ASSERT_EQ(d.stepMax.size(), 2u);
  EXPECT_DOUBLE_EQ(d.stepMax[0], 5);  // VP's |(3,4,0)| beats ST's 3
  EXPECT_DOUBLE_EQ(d.stepMin[1], 2);
  EXPECT_DOUBLE_EQ(d.bbox.max[0], 2);
  EXPECT_DOUBLE_EQ(d.bbox.max[2], 5);
  ASSERT_EQ(d.time.size(), 2u);
  EXPECT_DOUBLE_EQ(d.time[1], 1);  // no TIME: the step numbers
}

TEST(ListData, VonMisesOfATensor) {
  ListData d = read("TP(0,0,0){1,0,0, 0,0,0, 0,0,0};");
  EXPECT_DOUBLE_EQ(d.max, 1);  // uniaxial stress 1: von Mises 1
}

TEST(Reader, ErrorsCarryTheirOffset) {
  ListData d;
  std::string body = "SP(0,0,0){1};\nSP(0,0){2};";
  try {
    readPlainBody(body, d);
    FAIL() << "no error";
  } catch (const TextError& e) {
    EXPECT_EQ(e.offset, body.find("SP(0,0)"));
    EXPECT_STREQ(e.what(), "SP takes 3 coordinates (1 node), not 2");
  }
  ListData v;
  readPlainBody("ST(0,0,0,1,0,0,0,1,0){1,2};", v);
  EXPECT_THROW(v.finalize(), DataError);  // 2 values for 3 nodes
}

// A body read once from a buffer of huge pages (the parser's text, handed over): the
// pages decoded are given back as the reading advances, and every value is still read.
TEST(ListData, BodyReadOnceFromHugePages) {
  std::string body;
  for (int i = 0; i < 500000; ++i)
    body += "SP(" + std::to_string(i) + ",0.5,-1e-3){" + std::to_string(i % 7) + "};\n";
  const std::string text = "View \"v\" {\n" + body + "};\n";
  size_t cap = (text.size() + kHugePageSize) / kHugePageSize * kHugePageSize;
  char* buf = static_cast<char*>(allocateHugePages(cap));
  ASSERT_NE(buf, nullptr);
  std::memcpy(buf, text.data(), text.size());
  ListData d;
  readPlainBodyOnce(std::string_view(buf, text.size()), text.find('{') + 1, body.size(), d);
  d.finalize();
  ASSERT_GT(body.size(), 4 * kHugePageSize);  // past the first release, at 8 MB
  EXPECT_EQ(buf[2 * kHugePageSize], 0);       // released on the way: it reads as zero now
  std::free(buf);
  const ElementList& sp = d.lists[0];
  ASSERT_EQ(sp.count, 500000u);
  EXPECT_DOUBLE_EQ(sp.data[4 * 499999], 499999);
  EXPECT_DOUBLE_EQ(sp.data[4 * 499999 + 3], 499999 % 7);
  EXPECT_DOUBLE_EQ(d.bbox.min[2], -1e-3);
  EXPECT_DOUBLE_EQ(d.max, 6);
}

TEST(Writer, ParsedTextReadsBack) {
  ListData d = read(
      "TIME{0.5,2}; SQ2(0,0,0,1,0,0,1,1,0,0,1,0,.5,0,0,1,.5,0,.5,1,0,0,.5,0,.5,.5,0)"
      "{1,2,3,4,5,6,7,8,9,-9,-8,-7,-6,-5,-4,-3,-2,-1};");
  d.name = "q";
  std::string text = parsedText(d);
  size_t b = text.find('{') + 1, e = text.rfind("};");
  ListData back = read(text.substr(b, e - b));
  EXPECT_EQ(back.lists[3 * kQuadrangle].count, 1u);
  EXPECT_TRUE(back.lists[3 * kQuadrangle].order2);
  EXPECT_EQ(back.numTimeSteps, 2);
  EXPECT_DOUBLE_EQ(back.min, -9);
  EXPECT_DOUBLE_EQ(back.time[1], 2);
  EXPECT_EQ(back.lists[3 * kQuadrangle].data, d.lists[3 * kQuadrangle].data);
}

TEST(Combine, TimeStepsAndElements) {
  ListData a = read("SP(0,0,0){1}; SP(1,0,0){2};"), b = read("SP(0,0,0){10}; SP(1,0,0){20};");
  auto t = combineTimeSteps({&a, &b}, "x");
  EXPECT_EQ(t->name, "x_Combine");
  EXPECT_EQ(t->numTimeSteps, 2);
  EXPECT_EQ(t->lists[0].count, 2u);
  EXPECT_DOUBLE_EQ(t->lists[0].data[3 + 1], 10);  // element 0: x y z, step 0, step 1
  auto s = combineElements({&a, &b}, "y");
  EXPECT_EQ(s->lists[0].count, 4u);
  EXPECT_DOUBLE_EQ(s->max, 20);
  ListData c = read("SP(0,0,0){1,2};");
  EXPECT_THROW(combineElements({&a, &c}, "z"), DataError);  // 1 step against 2
}

// The sampler behind the PostView field: linear interpolation in the element holding
// the point (exact for a linear field), 3D elements before 2D ones, Gmsh's 5% tolerance
// in reference coordinates, nothing far outside.
TEST(ViewSampler, InterpolatesLinearlyInItsElements) {
  using namespace geovm::post;
  auto d = std::make_shared<ListData>();
  auto f = [](double x, double y, double z) { return 1 + 2 * x + 3 * y + 4 * z; };
  const double tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const double tv[3] = {f(0, 0, 0), f(1, 0, 0), f(0, 1, 0)};
  d->addElement(3 * kTriangle, false, tri, tv);
  const double tet[12] = {2, 0, 0, 3, 0, 0, 2, 1, 0, 2, 0, 1};
  const double sv[4] = {f(2, 0, 0), f(3, 0, 0), f(2, 1, 0), f(2, 0, 1)};
  d->addElement(3 * kTetrahedron, false, tet, sv);
  d->finalize();
  auto s = makeViewSampler(d);
  double v = 0;
  ASSERT_TRUE(s->value(0.25, 0.25, 0, v));
  EXPECT_NEAR(v, f(0.25, 0.25, 0), 1e-12);
  ASSERT_TRUE(s->value(2.2, 0.2, 0.3, v));
  EXPECT_NEAR(v, f(2.2, 0.2, 0.3), 1e-12);
  ASSERT_TRUE(s->value(1.02, 0, 0, v));  // within 5% of the triangle
  EXPECT_FALSE(s->value(1.5, 0.9, 0, v));
  EXPECT_FALSE(s->tensorOnly());
  auto empty = std::make_shared<ListData>();
  const double p[3] = {0, 0, 0}, pv[1] = {1};
  empty->addElement(3 * kPoint, false, p, pv);
  empty->finalize();
  EXPECT_THROW(makeViewSampler(empty), DataError);
}

// Tensor elements (a metric view, as t17's): no scalar value anywhere, the 9 components
// interpolated linearly in the element, nothing outside; the PostView field on such a view
// is anisotropic.
TEST(ViewSampler, InterpolatesTensors) {
  using namespace geovm::post;
  auto d = std::make_shared<ListData>();
  const double tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  double tv[27];
  for (int n = 0; n < 3; ++n)
    for (int k = 0; k < 9; ++k) tv[9 * n + k] = (n + 1) * (k + 1);  // node n: (n+1) * (k+1)
  d->addElement(3 * kTriangle + 2, false, tri, tv);
  d->finalize();
  auto s = makeViewSampler(d);
  EXPECT_TRUE(s->tensorOnly());
  EXPECT_TRUE(s->hasTensors());
  double v = 0, t[9];
  EXPECT_FALSE(s->value(0.25, 0.25, 0, v));
  ASSERT_TRUE(s->tensor(0.25, 0.25, 0, t));
  // Weights 0.5, 0.25, 0.25 on nodes 1, 2, 3: (0.5 + 0.5 + 0.75) * (k + 1).
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(t[k], 1.75 * (k + 1), 1e-12);
  EXPECT_FALSE(s->tensor(2, 2, 0, t));
}

// Mesh-based data: records by tag, min/max per step as Gmsh computes them while
// reading (vector norms), and the list data Save View writes (values at each node of
// the element for ElementData).
TEST(ModelData, StepsAndListConversion) {
  using namespace geovm;
  mesh::Mesh m;
  mesh::MeshEntity& e = m.entity(2, 1);
  e.addNode(1, 0, 0, 0);
  e.addNode(2, 1, 0, 0);
  e.addNode(3, 0, 1, 0);
  e.block(2).tags = {7};
  e.block(2).nodes = {1, 2, 3};
  post::ModelData d(post::ModelKind::ElementData);
  d.name = "e";
  post::ModelStep st;
  st.numComp = 3;
  double* v = st.addRecord(7, 1);
  v[0] = 3, v[1] = 4, v[2] = 0;
  st.noteLastRecord();
  st.time = 2.5;
  d.addToStep(1, std::move(st), 0);
  d.finalize(m);
  EXPECT_EQ(d.numTimeSteps, 2);
  EXPECT_DOUBLE_EQ(d.min, 5);
  EXPECT_DOUBLE_EQ(d.stepMin[0], 1e200);  // step 0 was never given
  EXPECT_DOUBLE_EQ(d.time[1], 2.5);
  auto l = d.toList(m);
  const post::ElementList& vt = l->lists[3 * post::kTriangle + 1];
  ASSERT_EQ(vt.count, 1u);
  EXPECT_EQ(vt.stride, 9 + 9);
  EXPECT_DOUBLE_EQ(vt.data[9 + 3], 3);  // node 2's x component
  EXPECT_DOUBLE_EQ(l->max, 5);
}

namespace {

std::string slurp(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  std::string s;
  if (!f) return s;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  std::fclose(f);
  return s;
}

}  // namespace

// Expected texts: gmsh 4.8.4's Save View of the same view in .stl and .txt.
TEST(Writer, StlAndTextAsGmsh) {
  ListData d = read(
      "ST(0,0,0,1,0,0,0,1,0.5){1,2,3,4,5,6}; SQ(0,0,1,1,0,1,1,1,1,0,1,1){1,2,3,4,5,6,7,8};"
      "VL(0,0,0,1,1,1){1,2,3,4,5,6,7,8,9,10,11,12};");
  d.time = {0, 2};
  std::string dir = testing::TempDir();
  ASSERT_EQ(writeStl(d, dir + "/v.stl"), "");
  EXPECT_EQ(slurp(dir + "/v.stl"),
            "solid Created by Gmsh\n"
            "facet normal 0 -0.447214 0.894427\n  outer loop\n    vertex 0 0 0\n"
            "    vertex 1 0 0\n    vertex 0 1 0.5\n  endloop\nendfacet\n"
            "facet normal 0 0 1\n  outer loop\n    vertex 0 0 1\n    vertex 1 0 1\n"
            "    vertex 1 1 1\n  endloop\nendfacet\n"
            "facet normal 0 0 1\n  outer loop\n    vertex 0 0 1\n    vertex 1 1 1\n"
            "    vertex 0 1 1\n  endloop\nendfacet\n"
            "endsolid Created by Gmsh\n");
  ASSERT_EQ(writeTxt(d, dir + "/v.txt"), "");
  EXPECT_EQ(slurp(dir + "/v.txt"),
            "0 0 0 0 0 0 0 1 2 3 0 0 0 0 1 1 1 4 5 6 \n"
            "0 0 0 1 0 0 0 1 0 0 0 1 1 0 0 2 0 0 0 1 0 1 0.5 3 \n"
            "0 0 0 2 0 0 1 1 0 0 0 2 1 0 1 2 0 0 0 2 1 1 1 3 0 0 0 2 0 1 1 4 \n"
            "1 2 0 0 0 0 0 7 8 9 1 2 0 0 1 1 1 10 11 12 \n"
            "1 2 0 1 0 0 0 4 1 2 0 1 1 0 0 5 1 2 0 1 0 1 0.5 6 \n"
            "1 2 0 2 0 0 1 5 1 2 0 2 1 0 1 6 1 2 0 2 1 1 1 7 1 2 0 2 0 1 1 8 \n");
  ListData empty = read("SL(0,0,0,1,0,0){1,2};");
  EXPECT_EQ(writeStl(empty, dir + "/e.stl"), "No surface elements to save");
}
