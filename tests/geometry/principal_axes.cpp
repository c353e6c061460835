// Specification of principal_axes: the PCA of the surface recovers known axes and variances,
// its moments agree with quadrature, and its frame, signs included, moves rigidly with the mesh.

#include "graspdb/geometry/principal_axes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "graspdb/geometry/detail/distance_quadrature.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

Pose random_rigid_motion(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Quat q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  Pose pose = Pose::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Vec3(normal(rng), normal(rng), normal(rng));
  return pose;
}

TriMesh moved(const TriMesh& mesh, const Pose& pose) {
  TriMesh out = mesh;
  for (Vec3& v : out.vertices) v = pose * v;
  return out;
}

// A tetrahedron with no symmetry: distinct variances and skew along every axis.
TriMesh irregular_tetrahedron() {
  TriMesh mesh;
  mesh.vertices = {Vec3(0.1, -0.2, 0.05), Vec3(2.0, 0.1, -0.1), Vec3(0.3, 1.1, 0.2),
                   Vec3(-0.2, 0.3, 0.6)};
  const Vec3 inside =
      (mesh.vertices[0] + mesh.vertices[1] + mesh.vertices[2] + mesh.vertices[3]) / 4;
  for (Triangle t : {Triangle{0, 1, 2}, Triangle{0, 1, 3}, Triangle{0, 2, 3}, Triangle{1, 2, 3}}) {
    const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    if ((b - a).cross(c - a).dot(a - inside) < 0.0) std::swap(t[1], t[2]);
    mesh.triangles.push_back(t);
  }
  return mesh;
}

void expect_orthonormal_right_handed(const PrincipalFrame& frame) {
  EXPECT_TRUE((frame.rotation.transpose() * frame.rotation).isIdentity(1e-12));
  EXPECT_NEAR(frame.rotation.determinant(), 1.0, 1e-12);
  EXPECT_GE(frame.variances[0], frame.variances[1]);
  EXPECT_GE(frame.variances[1], frame.variances[2]);
}

TEST(PrincipalAxes, BoxVariancesMatchTheFaceIntegrals) {
  const double a = 1.5, b = 0.75, c = 0.25;  // half edge lengths
  const PrincipalFrame frame = principal_axes(make_box(Vec3(2 * a, 2 * b, 2 * c)));
  expect_orthonormal_right_handed(frame);
  // Along x: the two x faces (area 4bc each) sit at x = +-a; the other four faces spread x
  // uniformly over [-a, a] (mean square a^2 / 3). Total area 8 (ab + bc + ca).
  const auto variance = [](double u, double v, double w) {
    return u * u * (v * w + (u * v + u * w) / 3.0) / (u * v + v * w + w * u);
  };
  EXPECT_NEAR(frame.variances[0], variance(a, b, c), 1e-14);
  EXPECT_NEAR(frame.variances[1], variance(b, c, a), 1e-14);
  EXPECT_NEAR(frame.variances[2], variance(c, a, b), 1e-14);
  EXPECT_NEAR(frame.center.norm(), 0.0, 1e-15);
}

TEST(PrincipalAxes, RecoversTheLongAxisOfARotatedElongatedBox) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const Pose pose = random_rigid_motion(rng);
    const PrincipalFrame frame = principal_axes(moved(make_box(Vec3(4.0, 1.0, 0.5)), pose));
    expect_orthonormal_right_handed(frame);
    EXPECT_NEAR(std::abs(frame.rotation.col(0).dot(pose.linear().col(0))), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(frame.rotation.col(1).dot(pose.linear().col(1))), 1.0, 1e-12);
    EXPECT_NEAR((frame.center - pose.translation()).norm(), 0.0, 1e-13);
  }
}

TEST(PrincipalAxes, FirstTwoAxesPointAlongTheSurfacesSkew) {
  const PrincipalFrame frame = principal_axes(irregular_tetrahedron());
  expect_orthonormal_right_handed(frame);
  EXPECT_TRUE(frame.skew_oriented[0]);
  EXPECT_TRUE(frame.skew_oriented[1]);
  EXPECT_GT(frame.third_moments[0], 0.0);
  EXPECT_GT(frame.third_moments[1], 0.0);
}

TEST(PrincipalAxes, ConeAxisPointsTowardsTheApex) {
  // The cone's surface is skewed towards its apex (the base disc is a heavy slab at z = 0, the
  // lateral surface thins out upwards), and its axis has the largest variance for h = 3 r.
  const PrincipalFrame frame = principal_axes(make_cone(1.0, 3.0, 48));
  EXPECT_NEAR(frame.rotation.col(0).z(), 1.0, 1e-12);
  EXPECT_TRUE(frame.skew_oriented[0]);
}

TEST(PrincipalAxes, MomentsMatchSevenPointQuadrature) {
  // The 7-point rule is exact for cubics, so it reproduces the closed-form moments.
  const TriMesh mesh = irregular_tetrahedron();
  const PrincipalFrame frame = principal_axes(mesh);
  using R = detail::Dunavant7;
  const double third = 1.0 / 3.0;
  const double points[7][4] = {{third, third, third, R::w0}, {R::a1, R::b1, R::b1, R::w1},
                               {R::b1, R::a1, R::b1, R::w1}, {R::b1, R::b1, R::a1, R::w1},
                               {R::a2, R::b2, R::b2, R::w2}, {R::b2, R::a2, R::b2, R::w2},
                               {R::b2, R::b2, R::a2, R::w2}};
  Vec3 second = Vec3::Zero();
  Vec3 cubic = Vec3::Zero();
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [a, b, c] = mesh.corners(t);
    const double tri_area = 0.5 * (b - a).cross(c - a).norm();
    area += tri_area;
    for (const auto& p : points) {
      const Vec3 y = frame.rotation.transpose() * (p[0] * a + p[1] * b + p[2] * c - frame.center);
      second += tri_area * p[3] * y.cwiseProduct(y);
      cubic += tri_area * p[3] * y.cwiseProduct(y).cwiseProduct(y);
    }
  }
  EXPECT_TRUE((second / area).isApprox(frame.variances, 1e-12));
  EXPECT_TRUE((cubic / area).isApprox(frame.third_moments, 1e-10));
}

TEST(PrincipalAxes, FrameRotatesWithTheMesh) {
  std::mt19937_64 rng(11);
  const TriMesh skewed = irregular_tetrahedron();
  const TriMesh symmetric = make_box(Vec3(3.0, 2.0, 1.0));
  for (const TriMesh* mesh : {&skewed, &symmetric}) {
    const PrincipalFrame base = principal_axes(*mesh);
    for (int trial = 0; trial < 10; ++trial) {
      const Pose pose = random_rigid_motion(rng);
      const PrincipalFrame frame = principal_axes(moved(*mesh, pose));
      EXPECT_TRUE(frame.rotation.isApprox(pose.linear() * base.rotation, 1e-10));
      EXPECT_NEAR((frame.center - pose * base.center).norm(), 0.0, 1e-12);
      EXPECT_TRUE(frame.variances.isApprox(base.variances, 1e-12));
      EXPECT_TRUE(frame.pose().isApprox(pose * base.pose(), 1e-10));
    }
  }
}

TEST(PrincipalAxes, SymmetricShapeFallsBackToTheVertexRule) {
  // A box has zero skew along every axis; each axis then points at vertex 0, (-1.5, -1, -0.5).
  const TriMesh box = make_box(Vec3(3.0, 2.0, 1.0));
  const PrincipalFrame frame = principal_axes(box);
  EXPECT_FALSE(frame.skew_oriented[0]);
  EXPECT_FALSE(frame.skew_oriented[1]);
  EXPECT_GT(frame.rotation.col(0).dot(box.vertices[0]), 0.0);
  EXPECT_GT(frame.rotation.col(1).dot(box.vertices[0]), 0.0);
  EXPECT_NEAR(frame.rotation.col(0).x(), -1.0, 1e-12);
  EXPECT_NEAR(frame.rotation.col(1).y(), -1.0, 1e-12);
}

TEST(PrincipalAxes, RefusesBadMeshes) {
  EXPECT_THROW(principal_axes(TriMesh{}), Error);
  TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  mesh.vertices[0].y() = std::nan("");
  EXPECT_THROW(principal_axes(mesh), Error);
  mesh = make_box(Vec3(1.0, 1.0, 1.0));
  mesh.triangles[0][0] = 100;
  EXPECT_THROW(principal_axes(mesh), Error);
}

}  // namespace
}  // namespace graspdb
