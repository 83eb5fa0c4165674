// Tests of post/: list data statistics, the plain-body reader (values, errors with their
// offsets), the parsed writer read back, and combining views. Values are worked out by
// hand from the data (the statistics rules are Gmsh 4.8.4's, checked against gmsh runs
// in tests/lang/views).
#include <gtest/gtest.h>

#include "post/io/pos_text.h"
#include "post/io/pos_write.h"
#include "post/views/combine.h"

using namespace geovm::post;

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
