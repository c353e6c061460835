// The descriptor tells shape classes apart: boxes of varied proportions, cylinders, tori,
// ellipsoids and cones, each drawn with seeded random proportions, sizes and poses, are on
// average closer to their own class than to any other, and each model's nearest neighbour
// (ShapeIndex, leave one out) is of its own class.

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "graspdb/core/random.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/shape/shape_index.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb {
namespace {

struct Model {
  std::string label;
  ZernikeDescriptor descriptor;
};

Pose random_pose_within_unit_box(Rng& rng) {
  Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  Pose pose = Pose::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return pose;
}

TriMesh random_member(const std::string& label, Rng& rng) {
  if (label == "box") return make_box(Vec3(1.0, rng.uniform(0.45, 0.75), rng.uniform(0.2, 0.35)));
  if (label == "cylinder") return make_cylinder(rng.uniform(0.2, 0.3), 1.5, 48);
  if (label == "torus") return make_torus(1.0, rng.uniform(0.2, 0.35), 64, 24);
  if (label == "cone") return make_cone(rng.uniform(0.45, 0.6), 1.0, 48);
  TriMesh ellipsoid = make_icosphere(1.0, 3);  // axes 1 : 0.8-0.95 : 0.65-0.8
  const Vec3 axes(1.0, rng.uniform(0.8, 0.95), rng.uniform(0.65, 0.8));
  for (Vec3& v : ellipsoid.vertices) v = v.cwiseProduct(axes);
  return ellipsoid;
}

const std::vector<Model>& models() {
  static const std::vector<Model> all = [] {
    Rng rng(4242);
    std::vector<Model> out;
    ZernikeScratch scratch;
    for (const std::string label : {"box", "cylinder", "torus", "cone", "ellipsoid"}) {
      for (int i = 0; i < 5; ++i) {
        const double size = rng.uniform(0.05, 2.0);
        TriMesh mesh = scaled_about(random_member(label, rng), size, Vec3::Zero());
        mesh = transformed(mesh, random_pose_within_unit_box(rng));
        out.push_back({label, zernike_descriptor(mesh, {}, scratch)});
      }
    }
    return out;
  }();
  return all;
}

TEST(ZernikeDiscrimination, ClassesAreCloserToThemselvesThanToEachOther) {
  const std::vector<Model>& all = models();
  std::map<std::pair<std::string, std::string>, std::pair<double, int>> sums;
  for (std::size_t a = 0; a < all.size(); ++a) {
    for (std::size_t b = 0; b < all.size(); ++b) {
      if (a == b) continue;
      auto& [sum, count] = sums[{all[a].label, all[b].label}];
      sum += (all[a].descriptor - all[b].descriptor).norm();
      ++count;
    }
  }
  const auto mean = [&](const std::string& x, const std::string& y) {
    const auto& [sum, count] = sums.at({x, y});
    return sum / count;
  };
  for (const std::string own : {"box", "cylinder", "torus", "cone", "ellipsoid"}) {
    for (const std::string other : {"box", "cylinder", "torus", "cone", "ellipsoid"}) {
      if (own == other) continue;
      EXPECT_LT(mean(own, own), mean(own, other)) << own << " vs " << other;
    }
  }
}

TEST(ZernikeDiscrimination, TheNearestOtherModelIsOfTheSameClass) {
  const std::vector<Model>& all = models();
  ShapeIndex index;
  for (std::size_t i = 0; i < all.size(); ++i) {
    index.add(static_cast<std::int64_t>(i), all[i].descriptor);
  }
  int correct = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto id = static_cast<std::int64_t>(i);
    const std::vector<ShapeMatch> nearest = index.k_nearest(all[i].descriptor, 1, ExcludeIds{id});
    ASSERT_EQ(nearest.size(), 1u);
    correct += all[static_cast<std::size_t>(nearest[0].id)].label == all[i].label;
  }
  EXPECT_EQ(correct, static_cast<int>(all.size()));
}

}  // namespace
}  // namespace graspdb
