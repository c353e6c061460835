// Scale selection and the neighbour policies on hand-made sources (analytic expectations).
#include "graspdb/planner/neighbour_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "graspdb/planner/scale_selection.hpp"

namespace graspdb {
namespace {

std::vector<SourceScale> versions(std::int64_t first_id, std::initializer_list<double> radii) {
  std::vector<SourceScale> out;
  std::int64_t id = first_id;
  for (const double r : radii) out.push_back({id++, r / 0.04, r});
  return out;
}

std::vector<std::int64_t> ids_of(const std::vector<Neighbour>& n) {
  std::vector<std::int64_t> out;
  for (const Neighbour& x : n) out.push_back(x.id);
  return out;
}

TEST(SelectScales, BracketsTheRadiusWithTheNearestVersionOnEachSide) {
  const auto v = versions(10, {0.03, 0.04, 0.05, 0.06});
  const auto s = select_scales(v, 0.045);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].scaled_model_id, 11);
  EXPECT_EQ(s[1].scaled_model_id, 12);
}

TEST(SelectScales, AcceptsVersionsInAnyOrder) {
  auto v = versions(10, {0.03, 0.04, 0.05, 0.06});
  std::reverse(v.begin(), v.end());
  const auto s = select_scales(v, 0.035);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].scaled_model_id, 10);
  EXPECT_EQ(s[1].scaled_model_id, 11);
}

TEST(SelectScales, AnEqualRadiusCountsAsTheSmallerVersion) {
  const auto v = versions(10, {0.03, 0.04, 0.05});
  const auto s = select_scales(v, 0.04);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].scaled_model_id, 11);
  EXPECT_EQ(s[1].scaled_model_id, 12);
}

TEST(SelectScales, OneVersionWhenTheModelIsOutsideTheRange) {
  const auto v = versions(10, {0.03, 0.04, 0.05});
  const auto small = select_scales(v, 0.01);
  ASSERT_EQ(small.size(), 1u);
  EXPECT_EQ(small[0].scaled_model_id, 10);
  const auto large = select_scales(v, 0.2);
  ASSERT_EQ(large.size(), 1u);
  EXPECT_EQ(large[0].scaled_model_id, 12);
  EXPECT_TRUE(select_scales({}, 0.04).empty());
}

TEST(SelectScales, RefusesABadRadius) {
  const auto v = versions(10, {0.03});
  EXPECT_THROW(select_scales(v, 0.0), Error);
  EXPECT_THROW(select_scales(v, std::nan("")), Error);
  const auto bad = versions(10, {-0.03});
  EXPECT_THROW(select_scales(bad, 0.04), Error);
}

/// Ten models: ids 1..10; labels alternate mug (odd) / bottle (even), all "container";
/// model 10 is a "tool". Descriptor of model i: (i, 0, 0); radii 0.01 i.
std::vector<SourceModel> hand_made_models() {
  std::vector<SourceModel> models;
  for (int i = 1; i <= 10; ++i) {
    SourceModel m;
    m.id = i;
    m.name = std::to_string(i);
    m.name.insert(0, 1, 'm');  // (not "m" + ...: a g++ 12 -Wrestrict false positive)
    if (i == 10) {
      m.label = {"tool"};
    } else {
      m.label = {i % 2 ? "mug" : "bottle", "container"};
    }
    m.descriptor = Eigen::Vector3d(i, 0, 0);
    m.scales = versions(100 * i, {0.008 * i, 0.01 * i, 0.012 * i});
    models.push_back(m);
  }
  return models;
}

TEST(ByZernike, PicksTheNearestDescriptorsInOrder) {
  const auto models = hand_made_models();
  NeighbourQuery q;
  q.descriptor = Eigen::Vector3d(4.2, 0, 0);
  const auto n = ByZernike{}.select(models, q, 3, {}, 0);
  EXPECT_EQ(ids_of(n), (std::vector<std::int64_t>{4, 5, 3}));
  EXPECT_NEAR(n[0].distance, 0.2, 1e-12);
  EXPECT_NEAR(n[1].distance, 0.8, 1e-12);
  for (std::size_t r = 0; r < n.size(); ++r) {
    EXPECT_EQ(n[r].rank, static_cast<int>(r));
    EXPECT_EQ(models[n[r].index].id, n[r].id);
  }
}

TEST(ByZernike, SkipsExcludedModelsAndModelsWithoutDescriptor) {
  auto models = hand_made_models();
  models[4].descriptor.resize(0);  // model 5
  NeighbourQuery q;
  q.descriptor = Eigen::Vector3d(4.2, 0, 0);
  const std::vector<std::int64_t> excluded{4};
  EXPECT_EQ(ids_of(ByZernike{}.select(models, q, 3, excluded, 0)), (std::vector<std::int64_t>{3, 6, 2}));
}

TEST(ByZernike, RefusesAQueryWithoutDescriptorOrOfAnotherSize) {
  const auto models = hand_made_models();
  NeighbourQuery q;
  EXPECT_THROW(ByZernike{}.select(models, q, 3, {}, 0), Error);
  q.descriptor = Eigen::Vector4d(1, 0, 0, 0);
  EXPECT_THROW(ByZernike{}.select(models, q, 3, {}, 0), Error);
}

TEST(ByClass, TakesTheFinestClassFirstThenCoarserClasses) {
  const auto models = hand_made_models();
  NeighbourQuery q;
  q.label = {"mug", "container"};
  const auto n = ByClass{}.select(models, q, 7, {}, 3);
  ASSERT_EQ(n.size(), 7u);
  // The five mugs (odd ids 1..9) at level 0, then two bottles at level 1; never the tool.
  for (std::size_t r = 0; r < 5; ++r) {
    EXPECT_EQ(n[r].id % 2, 1);
    EXPECT_EQ(n[r].distance, 0.0);
  }
  for (std::size_t r = 5; r < 7; ++r) {
    EXPECT_EQ(n[r].id % 2, 0);
    EXPECT_NE(n[r].id, 10);
    EXPECT_EQ(n[r].distance, 1.0);
  }
  const auto ids = ids_of(n);
  EXPECT_EQ(std::set<std::int64_t>(ids.begin(), ids.end()).size(), ids.size());
}

TEST(ByClass, FewerThanKWhenTheClassesHoldFewer) {
  const auto models = hand_made_models();
  NeighbourQuery q;
  q.label = {"tool"};
  EXPECT_EQ(ids_of(ByClass{}.select(models, q, 5, {}, 0)), (std::vector<std::int64_t>{10}));
  const std::vector<std::int64_t> excluded{10};
  EXPECT_TRUE(ByClass{}.select(models, q, 5, excluded, 0).empty());
}

TEST(ByClass, IsDeterministicBySeedAndTheSeedShufflesWithinAClass) {
  const auto models = hand_made_models();
  NeighbourQuery q;
  q.label = {"mug", "container"};
  const std::vector<std::int64_t> excluded{3};
  const auto a = ByClass{}.select(models, q, 4, excluded, 11);
  EXPECT_EQ(a, ByClass{}.select(models, q, 4, excluded, 11));
  std::set<std::vector<std::int64_t>> orders;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const auto n = ByClass{}.select(models, q, 4, excluded, seed);
    for (const Neighbour& x : n) {
      EXPECT_NE(x.id, 3);
      EXPECT_EQ(x.id % 2, 1);  // the four mugs left fill k = 4
    }
    orders.insert(ids_of(n));
  }
  EXPECT_GT(orders.size(), 1u);
}

TEST(ByClass, RefusesAQueryWithoutClass) {
  EXPECT_THROW(ByClass{}.select(hand_made_models(), NeighbourQuery{}, 3, {}, 0), Error);
}

TEST(Unordered, PicksModelsWhoseVersionsSpanTheRadiusFirst) {
  const auto models = hand_made_models();
  NeighbourQuery q;
  q.approximate_radius = 0.05;  // spanned by models 5 (0.04..0.06) and 6 (0.048..0.072)
  const auto n = Unordered{}.select(models, q, 4, {}, 9);
  ASSERT_EQ(n.size(), 4u);
  EXPECT_EQ((std::set<std::int64_t>{n[0].id, n[1].id}), (std::set<std::int64_t>{5, 6}));
  EXPECT_EQ(n[0].distance, 0.0);
  EXPECT_EQ(n[1].distance, 0.0);
  // Then by distance of the range: model 4 (ends at 0.048) before model 7 (starts at 0.056).
  EXPECT_EQ(n[2].id, 4);
  EXPECT_EQ(n[3].id, 7);
  EXPECT_NEAR(n[2].distance, std::log(0.05 / 0.048), 1e-12);
}

TEST(Unordered, IsDeterministicBySeedAndSkipsExcluded) {
  const auto models = hand_made_models();
  NeighbourQuery q;
  q.approximate_radius = 0.085;  // spanned by models 8, 9, 10 (8: 0.064..0.096)
  const std::vector<std::int64_t> excluded{9};
  std::set<std::vector<std::int64_t>> orders;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const auto n = Unordered{}.select(models, q, 2, excluded, seed);
    EXPECT_EQ(n, Unordered{}.select(models, q, 2, excluded, seed));
    EXPECT_EQ((std::set<std::int64_t>{n[0].id, n[1].id}), (std::set<std::int64_t>{8, 10}));
    orders.insert(ids_of(n));
  }
  EXPECT_EQ(orders.size(), 2u);
  NeighbourQuery bad;
  EXPECT_THROW(Unordered{}.select(models, bad, 2, {}, 0), Error);
}

}  // namespace
}  // namespace graspdb
