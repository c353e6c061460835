// Thread-safety smoke test: two threads running the same batch of every query kind on one
// const tree get exactly the answers of a single-threaded run.

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "brute_force.hpp"
#include "graspdb/collision/advance.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

// Every answer of one batch, flattened into numbers.
std::vector<double> run_batch(const AabbTree& tree) {
  std::mt19937_64 rng(601);
  const auto shapes = reference::link_like_shapes();
  const Aabb region = tree.bounds().inflated(0.02);
  std::vector<double> out;
  std::vector<MeshContact> contacts;
  AdvanceScratch advance;
  for (int i = 0; i < 400; ++i) {
    const AnyShape& shape = shapes[static_cast<std::size_t>(i) % shapes.size()];
    const Pose pose = reference::random_pose(rng, region);
    out.push_back(intersects(tree, shape, pose));
    find_contacts(tree, shape, pose, 0.003, contacts);
    for (const MeshContact& c : contacts) out.insert(out.end(), {c.distance, double(c.triangle)});
    if (const auto d = shape_distance(tree, shape, pose)) out.push_back(d->distance);
    if (const auto p = closest_point(tree, pose.translation())) out.push_back(p->distance);
    if (const auto h = ray_cast(tree, pose.translation(), pose.linear().col(0))) {
      out.push_back(h->distance);
    }
    if (i % 20 == 0) {
      Pose start = pose;
      start.translation() = region.hi;
      const Vec3 travel = tree.bounds().center() - start.translation();
      Pose moved = start;
      const double speed[] = {travel.norm()};
      const AdvanceResult m = advance_to_contact(
          speed, 1.0, 1e-4, [&](double t) { moved.translation() = start.translation() + t * travel; },
          [&](std::size_t, double cap) { return shape_distance_lower_bound(tree, shape, moved, cap, 1.0); },
          advance);
      out.insert(out.end(), {m.s, double(m.contact())});
    }
  }
  return out;
}

TEST(Threads, TwoThreadsGetTheSingleThreadedAnswers) {
  const AabbTree tree(make_torus(0.06, 0.02, 64, 32));
  const std::vector<double> expected = run_batch(tree);
  std::vector<double> first, second;
  std::thread a([&] { first = run_batch(tree); });
  std::thread b([&] { second = run_batch(tree); });
  a.join();
  b.join();
  EXPECT_EQ(first, expected);
  EXPECT_EQ(second, expected);
  EXPECT_GT(expected.size(), 1000u);
}

}  // namespace
}  // namespace graspdb
