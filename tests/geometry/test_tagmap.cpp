// TagMap (geometry/model_tagmap.h): the model's entity container keeps std::map's
// behaviour (ascending order, stable references, at() errors) for dense, negative and
// far tags, through insertions that move far tags into the dense range and erasures.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

#include "geometry/model_tagmap.h"

namespace geovm::geo {
namespace {

template <class T>
std::vector<std::pair<int, T>> items(const TagMap<T>& m) {
  std::vector<std::pair<int, T>> out;
  for (const auto& [k, v] : m) out.push_back({k, v});
  return out;
}
template <class T>
std::vector<std::pair<int, T>> items(const std::map<int, T>& m) {
  return {m.begin(), m.end()};
}

TEST(TagMap, OrderAcrossNegativeDenseAndFarTags) {
  TagMap<std::string> m;
  m.emplace(5, "five");
  m.emplace(1000000, "far");
  m.emplace(-3, "minus three");
  m.emplace(0, "zero");
  m.emplace(-7, "minus seven");
  m.emplace(2, "two");
  EXPECT_EQ(m.size(), 6u);
  const std::vector<std::pair<int, std::string>> want = {{-7, "minus seven"}, {-3, "minus three"},
                                                         {0, "zero"},         {2, "two"},
                                                         {5, "five"},         {1000000, "far"}};
  EXPECT_EQ(items(m), want);
  EXPECT_EQ(m.maxKey(), 1000000);
  EXPECT_EQ(m.at(-3), "minus three");
  EXPECT_THROW(m.at(4), std::out_of_range);
  EXPECT_EQ(m.count(1000000), 1u);
  EXPECT_EQ(m.count(999999), 0u);
  EXPECT_EQ(m.find(3), m.end());
  EXPECT_EQ(m.find(-7)->second, "minus seven");
}

TEST(TagMap, ReferencesSurviveGrowthAndMigration) {
  TagMap<int> m;
  m[3000] = 1;  // far from the count: kept apart, then the dense range reaches it
  int& r = m.at(3000);
  for (int k = 1; k <= 2000; k++) m[k] = k;
  EXPECT_EQ(&r, &m.at(3000));
  EXPECT_EQ(r, 1);
  EXPECT_EQ(m.maxKey(), 3000);
  EXPECT_EQ(m.size(), 2001u);
  int prev = 0, n = 0;
  for (const auto& [k, v] : m) {
    EXPECT_LT(prev, k);
    prev = k;
    n++;
  }
  EXPECT_EQ(n, 2001);
}

TEST(TagMap, MatchesStdMapUnderRandomOperations) {
  std::mt19937 rng(7);
  TagMap<int> m;
  std::map<int, int> ref;
  for (int step = 0; step < 20000; step++) {
    const int op = rng() % 10;
    // Mostly small tags, some negative and some far ones.
    int k = int(rng() % 500);
    if (rng() % 20 == 0) k = -int(rng() % 50);
    if (rng() % 50 == 0) k = 100000 + int(rng() % 1000);
    if (op < 6) {
      const bool a = m.try_emplace(k, step).second, b = ref.try_emplace(k, step).second;
      ASSERT_EQ(a, b);
    } else if (op < 9) {
      ASSERT_EQ(m.erase(k), ref.erase(k));
    } else {
      auto it = m.find(k);
      if (it != m.end()) {
        auto next = m.erase(it);
        auto rnext = ref.erase(ref.find(k));
        ASSERT_EQ(next == m.end(), rnext == ref.end());
        if (rnext != ref.end()) {
          ASSERT_EQ(next->first, rnext->first);
        }
      }
    }
    ASSERT_EQ(m.size(), ref.size());
    if (step % 1000 == 0) {
      ASSERT_EQ(items(m), items(ref));
    }
  }
  EXPECT_EQ(items(m), items(ref));
  EXPECT_EQ(erase_if(m, [](const auto& kv) { return kv.first % 2 == 0; }),
            std::erase_if(ref, [](const auto& kv) { return kv.first % 2 == 0; }));
  EXPECT_EQ(items(m), items(ref));
  EXPECT_EQ(m.maxKey(), ref.rbegin()->first);
}

TEST(TagMap, CopyMoveAndClear) {
  TagMap<std::vector<int>> m;
  for (int k = 0; k < 100; k++) m[k * 3] = {k, k};
  m[-1] = {-1};
  TagMap<std::vector<int>> c = m;
  EXPECT_EQ(items(c), items(m));
  TagMap<std::vector<int>> moved = std::move(c);
  EXPECT_EQ(items(moved), items(m));
  EXPECT_TRUE(c.empty());
  m.clear();
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(m.begin(), m.end());
  m[4] = {4};
  EXPECT_EQ(m.size(), 1u);
  EXPECT_EQ(moved.at(297), (std::vector<int>{99, 99}));
  // The moved-to map keeps filling its pool where the source left off.
  for (int k = 300; k < 5000; k++) moved[k] = {k};
  EXPECT_EQ(moved.size(), 101u + 4700u);
  EXPECT_EQ(moved.at(4999), (std::vector<int>{4999}));
  EXPECT_EQ(moved.at(3), (std::vector<int>{1, 1}));
  TagMap<std::vector<int>> assigned;
  assigned[1] = {1};
  assigned = std::move(moved);
  for (int k = 5000; k < 6000; k++) assigned[k] = {k};
  EXPECT_EQ(assigned.size(), 4801u + 1000u);
  EXPECT_EQ(assigned.count(1), 0u);
}

}  // namespace
}  // namespace geovm::geo
