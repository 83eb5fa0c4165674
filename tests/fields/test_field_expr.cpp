// The MathEval expression compiler: values, precedence, functions, field slots, errors.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/fields/field_expr.h"

namespace geovm::mesh {
namespace {

double run(const char* src, double x = 0, double y = 0, double z = 0, const double* f = nullptr) {
  FieldExpression e;
  std::string err;
  EXPECT_TRUE(e.compile(src, err)) << src << ": " << err;
  return e.eval(x, y, z, f);
}

std::string error(const char* src) {
  FieldExpression e;
  std::string err;
  EXPECT_FALSE(e.compile(src, err)) << src;
  EXPECT_FALSE(e.valid());
  return err;
}

TEST(FieldExpr, Arithmetic) {
  EXPECT_DOUBLE_EQ(run("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(run("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(run("2^3^2"), 512);  // right-associative
  EXPECT_DOUBLE_EQ(run("-2^2"), -4);    // the power binds tighter than unary minus
  EXPECT_DOUBLE_EQ(run("7 % 4"), 3);
  EXPECT_DOUBLE_EQ(run("1. / 4 + .5 + 1e-1"), 0.85);
  EXPECT_DOUBLE_EQ(run("x*x + y - z", 3, 2, 1), 10);
  EXPECT_DOUBLE_EQ(run("(x < 1) + (y >= 2) + (x == 3) + (x != 3) + (1 && 0) + (0 || 2)", 3, 2), 3);
}

TEST(FieldExpr, FunctionsAreCaseInsensitive) {
  EXPECT_DOUBLE_EQ(run("Cos(2*3.14*x)/5 + 0.21", 0.3), std::cos(2 * 3.14 * 0.3) / 5 + 0.21);
  EXPECT_DOUBLE_EQ(run("cos(4*3.14*x) * sin(4*3.14*y) / 10 + 0.101", 0.2, 0.7),
                   std::cos(4 * 3.14 * 0.2) * std::sin(4 * 3.14 * 0.7) / 10 + 0.101);
  EXPECT_DOUBLE_EQ(
      run("Sqrt(x) + EXP(0) + Log(e) + Fabs(-2) + Atan2(1, 1) + Min(3, x) + Max(3, x)", 4),
      2 + 1 + 1 + 2 + M_PI / 4 + 3 + 4);
  EXPECT_DOUBLE_EQ(run("Pi"), M_PI);
}

TEST(FieldExpr, FieldSlotsInOrderOfFirstUse) {
  FieldExpression e;
  std::string err;
  ASSERT_TRUE(e.compile("F4^3 + F1 * F4 + 0.0015", err));
  ASSERT_EQ(e.fields(), (std::vector<int>{4, 1}));
  const double f[2] = {0.5, 2.0};  // F4, F1
  EXPECT_DOUBLE_EQ(e.eval(0, 0, 0, f), 0.125 + 1.0 + 0.0015);
}

TEST(FieldExpr, Errors) {
  EXPECT_NE(error("0.1 + Sinus(x)").find("unknown function 'Sinus' with 1 argument(s)"),
            std::string::npos);
  EXPECT_NE(error("1 + * 2").find("unexpected '*' at character 5"), std::string::npos);
  EXPECT_NE(error("(1 + 2").find("missing ')'"), std::string::npos);
  EXPECT_NE(error("X + 1").find("unknown variable 'X'"), std::string::npos);
  EXPECT_NE(error("Atan2(1)").find("unknown function 'Atan2' with 1 argument(s)"),
            std::string::npos);
  EXPECT_NE(error("").find("unexpected end of expression"), std::string::npos);
  EXPECT_NE(error("1 2").find("unexpected '2'"), std::string::npos);
  std::string deep;
  for (int i = 0; i < 70; ++i) deep += "1+(";
  deep += "1";
  deep += std::string(70, ')');
  EXPECT_NE(error(deep.c_str()).find("too deeply nested"), std::string::npos);
}

}  // namespace
}  // namespace geovm::mesh
