// Specification of ShapeIndex: k nearest by L2 against a full sort of every distance (ties by
// id), exclusions by id set and by predicate, small and degenerate k, lookups, thread safety
// and bad input.

#include "graspdb/shape/shape_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "graspdb/core/random.hpp"

namespace graspdb {
namespace {

// Descriptors with Zernike-like magnitudes: larger in the first coordinates.
Eigen::VectorXd random_descriptor(Rng& rng, std::size_t dimension) {
  Eigen::VectorXd d(static_cast<Eigen::Index>(dimension));
  for (std::size_t i = 0; i < dimension; ++i) {
    d[static_cast<Eigen::Index>(i)] = rng.uniform() / (1.0 + 0.05 * static_cast<double>(i));
  }
  return d;
}

// Every distance, sorted by (distance, id): the obviously right answer.
std::vector<ShapeMatch> reference(const std::vector<std::int64_t>& ids,
                                  const std::vector<Eigen::VectorXd>& rows,
                                  const Eigen::VectorXd& query, std::size_t k,
                                  const std::vector<std::int64_t>& excluded) {
  std::vector<ShapeMatch> all;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (std::find(excluded.begin(), excluded.end(), ids[i]) != excluded.end()) continue;
    double sum = 0.0;
    for (Eigen::Index j = 0; j < query.size(); ++j) sum += std::pow(rows[i][j] - query[j], 2);
    all.push_back({ids[i], sum});
  }
  std::sort(all.begin(), all.end(), [](const ShapeMatch& a, const ShapeMatch& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
  });
  all.resize(std::min(k, all.size()));
  for (ShapeMatch& m : all) m.distance = std::sqrt(m.distance);
  return all;
}

TEST(ShapeIndex, KNearestMatchesAFullSort) {
  Rng rng(99);
  for (const std::size_t dimension : {121u, 7u, 16u, 40u}) {
    ShapeIndex index(dimension);
    std::vector<std::int64_t> ids;
    std::vector<Eigen::VectorXd> rows;
    for (int i = 0; i < 800; ++i) {
      // Ids out of order and sparse, so id order is not insertion order.
      const auto id = static_cast<std::int64_t>((i * 7919) % 100003) - 5000;
      ids.push_back(id);
      rows.push_back(random_descriptor(rng, dimension));
      index.add(id, rows.back());
    }
    for (int q = 0; q < 60; ++q) {
      const Eigen::VectorXd query = q % 3 == 0 ? rows[static_cast<std::size_t>(q)]
                                               : random_descriptor(rng, dimension);
      const std::size_t k = 1 + rng.below(30);
      std::vector<std::int64_t> excluded;
      for (int e = 0; e < q % 4; ++e) excluded.push_back(ids[rng.below(ids.size())]);
      const auto expected = reference(ids, rows, query, k, excluded);
      const auto got = index.k_nearest(query, k, ExcludeIds(excluded));
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].id, expected[i].id) << "dimension " << dimension << " query " << q;
        // Same terms, summed in another order.
        EXPECT_NEAR(got[i].distance, expected[i].distance, 1e-14);
      }
    }
  }
}

TEST(ShapeIndex, TiesAreBrokenByAscendingId) {
  ShapeIndex index(3);
  const Eigen::Vector3d same(1.0, 2.0, 3.0);
  for (const std::int64_t id : {40, 7, 19, -3, 12}) index.add(id, same);
  index.add(5, Eigen::Vector3d(1.0, 2.0, 3.5));
  const auto got = index.k_nearest(Eigen::Vector3d(1.0, 2.0, 3.0), 4);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0], (ShapeMatch{-3, 0.0}));
  EXPECT_EQ(got[1], (ShapeMatch{7, 0.0}));
  EXPECT_EQ(got[2], (ShapeMatch{12, 0.0}));
  EXPECT_EQ(got[3], (ShapeMatch{19, 0.0}));
  // A query equidistant from two entries.
  ShapeIndex line(1);
  line.add(2, Eigen::Matrix<double, 1, 1>(1.0));
  line.add(1, Eigen::Matrix<double, 1, 1>(-1.0));
  const auto tie = line.k_nearest(Eigen::Matrix<double, 1, 1>(0.0), 1);
  ASSERT_EQ(tie.size(), 1u);
  EXPECT_EQ(tie[0].id, 1);
  EXPECT_EQ(tie[0].distance, 1.0);
}

TEST(ShapeIndex, ExclusionByPredicateAndSmallK) {
  ShapeIndex index(2);
  for (std::int64_t id = 0; id < 10; ++id) {
    index.add(id, Eigen::Vector2d(static_cast<double>(id), 0.0));
  }
  const Eigen::Vector2d query(0.2, 0.0);
  const auto odd = index.k_nearest(query, 3, [](std::int64_t id) { return id % 2 == 0; });
  ASSERT_EQ(odd.size(), 3u);
  EXPECT_EQ(odd[0].id, 1);
  EXPECT_EQ(odd[1].id, 3);
  EXPECT_EQ(odd[2].id, 5);
  EXPECT_NEAR(odd[0].distance, 0.8, 1e-15);
  EXPECT_TRUE(index.k_nearest(query, 0).empty());
  EXPECT_EQ(index.k_nearest(query, 50).size(), 10u);  // fewer than k remain
  EXPECT_TRUE(index.k_nearest(query, 5, [](std::int64_t) { return true; }).empty());
  EXPECT_TRUE(ShapeIndex(2).k_nearest(query, 3).empty());
  // The output vector is reused.
  std::vector<ShapeMatch> out(7, ShapeMatch{99, 9.0});
  index.k_nearest(query, 2, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].id, 0);
  EXPECT_EQ(out[1].id, 1);
}

TEST(ShapeIndex, LookupsReturnWhatWasAdded) {
  Rng rng(3);
  ShapeIndex index;
  EXPECT_EQ(index.dimension(), 121u);
  EXPECT_TRUE(index.empty());
  const Eigen::VectorXd a = random_descriptor(rng, 121);
  const Eigen::VectorXd b = random_descriptor(rng, 121);
  index.add(17, a);
  index.add(4, b);
  EXPECT_EQ(index.size(), 2u);
  EXPECT_TRUE(index.contains(4));
  EXPECT_FALSE(index.contains(5));
  ASSERT_EQ(index.ids().size(), 2u);
  EXPECT_EQ(index.ids()[0], 17);
  EXPECT_EQ(index.descriptor(4), b);
  EXPECT_EQ(index.descriptor(17), a);
  const auto nearest = index.k_nearest(a, 1);
  ASSERT_EQ(nearest.size(), 1u);
  EXPECT_EQ(nearest[0], (ShapeMatch{17, 0.0}));
}

TEST(ShapeIndex, ConcurrentQueriesAgreeWithSerialOnes) {
  Rng rng(8);
  ShapeIndex index;
  std::vector<Eigen::VectorXd> queries;
  for (std::int64_t id = 0; id < 2000; ++id) index.add(id, random_descriptor(rng, 121));
  for (int q = 0; q < 50; ++q) queries.push_back(random_descriptor(rng, 121));
  std::vector<std::vector<ShapeMatch>> serial;
  for (const auto& q : queries) serial.push_back(index.k_nearest(q, 5));
  std::vector<std::vector<std::vector<ShapeMatch>>> parallel(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      for (const auto& q : queries) parallel[t].push_back(index.k_nearest(q, 5));
    });
  }
  for (std::thread& t : threads) t.join();
  for (const auto& p : parallel) EXPECT_EQ(p, serial);
}

TEST(ShapeIndex, BadInputIsAnError) {
  EXPECT_THROW(ShapeIndex(0), Error);
  ShapeIndex index(3);
  index.add(1, Eigen::Vector3d(0, 0, 0));
  EXPECT_THROW(index.add(1, Eigen::Vector3d(1, 1, 1)), Error);  // duplicate id
  EXPECT_THROW(index.add(2, Eigen::Vector2d(1, 1)), Error);     // wrong size
  EXPECT_THROW(index.add(3, Eigen::Vector3d(0, std::nan(""), 0)), Error);
  EXPECT_THROW(index.add(4, Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity())),
               Error);
  EXPECT_EQ(index.size(), 1u);  // nothing half-added
  EXPECT_THROW(index.k_nearest(Eigen::Vector2d(0, 0), 1), Error);
  EXPECT_THROW(index.k_nearest(Eigen::Vector3d(std::nan(""), 0, 0), 1), Error);
  EXPECT_THROW(index.descriptor(2), Error);
}

}  // namespace
}  // namespace graspdb
