// Specification of thread safety: many threads evaluating grasps at once, each with its own
// scratch, get exactly the results of a serial run (Qhull runs with one context per call).

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "graspdb/quality/grasp_quality.hpp"
#include "quality_support.hpp"

namespace graspdb {
namespace {

TEST(Threads, ConcurrentEvaluationMatchesSerial) {
  std::mt19937_64 rng(1);
  std::vector<std::vector<Wrench>> sets;
  for (int i = 0; i < 48; ++i) {
    sets.push_back(testing::wrenches(PointWithFriction<4>{}, testing::sphere_grasp(rng, 4, 0.7)));
  }
  std::vector<GraspQuality> serial(sets.size());
  QualityScratch scratch;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    serial[i] = grasp_quality(sets[i], scratch, VolumePolicy::always);
  }
  std::vector<GraspQuality> parallel(sets.size());
  std::vector<double> fast(sets.size());
  std::vector<std::thread> workers;
  const std::size_t threads = 4;
  for (std::size_t t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      QualityScratch own;
      for (std::size_t i = t; i < sets.size(); i += threads) {
        parallel[i] = grasp_quality(sets[i], own, VolumePolicy::always);
        fast[i] = epsilon_quality(sets[i], own).epsilon;
      }
    });
  }
  for (std::thread& worker : workers) worker.join();
  for (std::size_t i = 0; i < sets.size(); ++i) {
    EXPECT_EQ(parallel[i].epsilon, serial[i].epsilon) << i;
    EXPECT_EQ(parallel[i].volume, serial[i].volume) << i;
    EXPECT_EQ(parallel[i].status, serial[i].status) << i;
    EXPECT_EQ(fast[i], epsilon_quality(sets[i], scratch).epsilon) << i;
  }
}

}  // namespace
}  // namespace graspdb
