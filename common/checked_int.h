// Whole numbers from script values: a tag, a count or an integer option arrives as a
// double and keeps its integer part (toward zero), as Gmsh's (int) casts do everywhere
// (`Point(2.7)` is point 2, `Transfinite Curve{1} = 4.7` puts 4 nodes); NaN or a value
// outside the int range is an error naming what it was for, instead of wrapping around
// (int(lround(3e9)) is -1294967296). Used by stdlib (tags, counts, options) and by the modules that
// read integer options themselves (fields, boundary layers).
#pragma once
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "common/source_loc.h"

namespace geovm {

inline int checkedInt(double d, const char* what) {
  if (!(std::abs(d) <= double(std::numeric_limits<int>::max())))
    throw ScriptError(fmt::format("{}: {} is not a valid tag or count (at most {})", what,
                                  std::isnan(d) ? "NaN" : fmt::format("{:g}", d),
                                  std::numeric_limits<int>::max()));
  return int(d);
}

}  // namespace geovm
