#include "graspdb/shape/alignment.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "graspdb/collision/closest_point.hpp"
#include "graspdb/dataset/box_union.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/shape/icp.hpp"

namespace graspdb {
namespace {

/// An L-shaped block with a stub on one corner: skewed along every principal axis, with
/// three distinct variances, so its principal frame is fully determined.
TriMesh asymmetric_block() {
  const std::array<Aabb, 3> boxes{Aabb{Vec3(0, 0, 0), Vec3(0.08, 0.03, 0.02)},
                                  Aabb{Vec3(0, 0.03, 0), Vec3(0.03, 0.06, 0.02)},
                                  Aabb{Vec3(0, 0, 0.02), Vec3(0.02, 0.02, 0.035)}};
  return make_box_union(boxes);
}

Pose known_motion() {
  Pose m = Pose::Identity();
  m.linear() = Eigen::AngleAxisd(0.9, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  m.translation() = Vec3(0.3, -0.1, 0.05);
  return m;
}

double rotation_error(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
}

/// `pose` rotated further by `angle` about `axis` through `centre`.
Pose perturbed(const Pose& pose, double angle, const Vec3& axis, const Vec3& centre) {
  Pose r = Pose::Identity();
  r.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  r.translation() = centre - r.linear() * centre;
  return r * pose;
}

TEST(PcaAlignment, RecoversAKnownRigidMotionOfAnAsymmetricModel) {
  const TriMesh block = asymmetric_block();
  const Object neighbour(block, "neighbour");
  const Object model(transformed(block, known_motion()), "model");
  const Pose t = pca_alignment(alignment_frame(model), alignment_frame(neighbour));
  EXPECT_LT((t.matrix() - known_motion().matrix()).cwiseAbs().maxCoeff(), 1e-9);
  // Every vertex lands on its image.
  for (std::size_t i = 0; i < block.vertices.size(); ++i) {
    EXPECT_LT((t * block.vertices[i] - model.mesh().vertices[i]).norm(), 1e-9);
  }
}

TEST(PcaAlignment, CandidatesAreProperRotationsColocatingTheCentres) {
  const Object neighbour(asymmetric_block(), "neighbour");
  const Object model(transformed(asymmetric_block(), known_motion()), "model");
  const AlignmentFrame a = alignment_frame(model), b = alignment_frame(neighbour);
  const auto candidates = pca_alignment_candidates(a, b);
  EXPECT_EQ(candidates[0].matrix(), pca_alignment(a, b).matrix());
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_NEAR(candidates[c].linear().determinant(), 1.0, 1e-12);
    EXPECT_LT((candidates[c] * b.center - a.center).norm(), 1e-12);
    for (std::size_t d = 0; d < c; ++d) {
      EXPECT_GT(rotation_error(candidates[c], candidates[d]), 3.0);  // pi apart
    }
  }
}

TEST(PcaAlignment, RefusesFramesThatAreNotProperRotations) {
  AlignmentFrame good;
  AlignmentFrame reflected;
  reflected.axes = Vec3(1, 1, -1).asDiagonal();
  AlignmentFrame sheared;
  sheared.axes(0, 1) = 0.2;
  AlignmentFrame nan;
  nan.center.x() = std::nan("");
  EXPECT_THROW(pca_alignment(good, reflected), Error);
  EXPECT_THROW(pca_alignment(sheared, good), Error);
  EXPECT_THROW(pca_alignment(nan, good), Error);
  EXPECT_THROW(pca_alignment(good, good, 4), Error);
  EXPECT_NO_THROW(pca_alignment(good, good, 3));
}

TEST(SampleSurface, IsDeterministicAndOnTheSurface) {
  const Object block(asymmetric_block(), "block");
  const auto a = sample_surface(block.mesh(), 200, 5);
  const auto b = sample_surface(block.mesh(), 200, 5);
  const auto c = sample_surface(block.mesh(), 200, 6);
  ASSERT_EQ(a.size(), 200u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (const Vec3& p : a) EXPECT_LT(closest_point(block.tree(), p)->distance, 1e-12);
}

TEST(Icp, RecoversTheRotationFromAPerturbedStart) {
  const TriMesh block = asymmetric_block();
  const Object model(transformed(block, known_motion()), "model");
  const Pose start = perturbed(known_motion(), 0.2, Vec3(0.3, -1, 0.5), model.center());
  IcpOptions o;
  o.samples = 300;
  o.iterations = 60;
  o.tolerance = 1e-7;
  const std::array<Pose, 1> starts{start};
  const IcpResult r = refine_alignment_icp(block, model, starts, 1.0, o);
  EXPECT_NEAR(rotation_error(start, known_motion()), 0.2, 1e-9);
  EXPECT_LT(rotation_error(r.alignment, known_motion()), 0.01);
  EXPECT_LT(r.rms, 0.2 * r.rms_start);
  // Rotation only: the centres stay co-located.
  EXPECT_LT((r.alignment * Object(block).center() - model.center()).norm(), 1e-9);
}

TEST(Icp, StartsFromTheBestFittingCandidateAndMatchesAcrossSizes) {
  const TriMesh block = asymmetric_block();
  const Object neighbour(block, "neighbour");
  const TriMesh big = scaled_about(block, 1.3, neighbour.center());
  const Object model(transformed(big, known_motion()), "model");
  auto candidates = pca_alignment_candidates(alignment_frame(model), alignment_frame(neighbour));
  std::swap(candidates[0], candidates[2]);  // the right one now third
  IcpOptions o;
  o.samples = 200;
  const IcpResult r = refine_alignment_icp(block, model, candidates, 1.3, o);
  EXPECT_EQ(r.start, 2);
  EXPECT_LT(rotation_error(r.alignment, known_motion()), 1e-3);
  EXPECT_LT(r.rms, 1e-3);
}

TEST(Icp, RefusesBadInput) {
  const Object model(asymmetric_block(), "model");
  const std::array<Pose, 1> starts{Pose::Identity()};
  EXPECT_THROW(refine_alignment_icp(model.mesh(), model, std::span<const Pose>{}, 1.0), Error);
  EXPECT_THROW(refine_alignment_icp(model.mesh(), model, starts, 0.0), Error);
  IcpOptions bad;
  bad.trim = 0.0;
  EXPECT_THROW(refine_alignment_icp(model.mesh(), model, starts, 1.0, bad), Error);
  Pose nan = Pose::Identity();
  nan.translation().x() = std::nan("");
  const std::array<Pose, 1> nan_starts{nan};
  EXPECT_THROW(refine_alignment_icp(model.mesh(), model, nan_starts, 1.0), Error);
}

}  // namespace
}  // namespace graspdb
