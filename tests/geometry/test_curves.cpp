#include <gtest/gtest.h>
#include "geometry/model.h"
using namespace geovm::geo;
TEST(Curves, Placeholder) { Model m; m.addPoint(1, {0,0,0}); EXPECT_TRUE(m.exists(0,1)); }
