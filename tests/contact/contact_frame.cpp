// Specification of the contact frame: GraspIt!'s tangent basis (src/contact/contact.cpp), an
// orthonormal right-handed frame for every normal, and make_contact's normalisation.

#include "graspdb/contact/contact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace graspdb {
namespace {

TEST(ContactFrame, NormalAlongZUsesTheXAxisRule) {
  // u = n x x = (0, 0, 1) x (1, 0, 0) = (0, 1, 0); v = n x u = (0, 0, 1) x (0, 1, 0) = (-1, 0, 0).
  const Mat3 f = contact_frame(Vec3::UnitZ());
  EXPECT_TRUE(f.col(0).isApprox(Vec3(0, 1, 0), 1e-15)) << f;
  EXPECT_TRUE(f.col(1).isApprox(Vec3(-1, 0, 0), 1e-15)) << f;
  EXPECT_TRUE(f.col(2).isApprox(Vec3::UnitZ(), 1e-15)) << f;
}

TEST(ContactFrame, NormalAlongXSwitchesToTheZAxis) {
  // n parallel to x: u = n x z = (1, 0, 0) x (0, 0, 1) = (0, -1, 0); v = n x u = (0, 0, -1).
  const Mat3 f = contact_frame(Vec3::UnitX());
  EXPECT_TRUE(f.col(0).isApprox(Vec3(0, -1, 0), 1e-15)) << f;
  EXPECT_TRUE(f.col(1).isApprox(Vec3(0, 0, -1), 1e-15)) << f;
  const Mat3 g = contact_frame(-Vec3::UnitX());
  EXPECT_TRUE(g.col(0).isApprox(Vec3(0, 1, 0), 1e-15)) << g;
}

TEST(ContactFrame, IsOrthonormalAndRightHandedForRandomNormals) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 1000; ++i) {
    Vec3 n;
    for (int k = 0; k < 3; ++k) n[k] = gauss(rng);
    n.normalize();
    const Mat3 f = contact_frame(n);
    EXPECT_LT((f.transpose() * f - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(f.determinant(), 1.0, 1e-14);
    EXPECT_TRUE(f.col(2).isApprox(n, 1e-15));
  }
}

TEST(ContactFrame, NearlyXNormalsStayOrthonormal) {
  // Within 1e-6 rad of x the rule switches to z; on both sides the frame is a valid basis.
  for (const double tilt : {1e-3, 1e-6, 9e-7, 1e-9, 0.0}) {
    const Vec3 n = Vec3(1.0, tilt, 0.0).normalized();
    const Mat3 f = contact_frame(n);
    EXPECT_LT((f.transpose() * f - Mat3::Identity()).norm(), 1e-12) << tilt;
  }
}

TEST(MakeContact, NormalisesTheNormalAndKeepsTheRest) {
  const Contact c = make_contact(Vec3(1, 2, 3), Vec3(0, 0, -5), 0.4, 7);
  EXPECT_TRUE(c.normal.isApprox(Vec3(0, 0, -1), 1e-15));
  EXPECT_EQ(c.point, Vec3(1, 2, 3));
  EXPECT_EQ(c.mu, 0.4);
  EXPECT_EQ(c.link, 7);
  EXPECT_TRUE(c.frame.col(2).isApprox(c.normal, 1e-15));
}

TEST(MakeContact, ZeroNormalGivesANonFiniteFrameInsteadOfCrashing) {
  const Contact c = make_contact(Vec3::Zero(), Vec3::Zero(), 0.5);
  EXPECT_FALSE(c.frame.allFinite());
}

}  // namespace
}  // namespace graspdb
