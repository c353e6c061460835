// Specification of epsilon, volume and closure on cases whose answer follows by hand: regular
// polytopes in wrench space, and symmetric contact sets on a cube and a sphere. Every case is
// checked on the fast path and on Qhull's hull.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graspdb/quality/grasp_quality.hpp"
#include "quality_support.hpp"

namespace graspdb {
namespace {

std::vector<Wrench> cross_polytope(double shift = 0.0) {
  std::vector<Wrench> w;
  for (int k = 0; k < 6; ++k) {
    w.push_back(Wrench::Unit(k) + shift * Wrench::Unit(0));
    w.push_back(-Wrench::Unit(k) + shift * Wrench::Unit(0));
  }
  return w;
}

void expect_epsilon(const std::vector<Wrench>& w, double expected, double tolerance) {
  QualityScratch scratch;
  EXPECT_NEAR(epsilon_quality(w, scratch).epsilon, expected, tolerance);
  EXPECT_NEAR(epsilon_quality_qhull(w).epsilon, expected, tolerance);
}

TEST(Analytic, CrossPolytopeHasEpsilonOneOverRootSixAndVolume64Over720) {
  // conv(+-e_k) = {x : |x|_1 <= 1}; its facets s . x = 1 (s a sign vector) have the unit normal
  // s / sqrt 6 and lie at 1 / sqrt 6 from the origin. The 6-D cross-polytope of radius 1 has
  // volume 2^6 / 6!.
  const auto w = cross_polytope();
  expect_epsilon(w, 1.0 / std::sqrt(6.0), 1e-15);
  const HullQuality q = hull_quality(w);
  EXPECT_NEAR(q.volume, 64.0 / 720.0, 1e-15);
  EXPECT_EQ(q.facets, 64u);
  EXPECT_TRUE(q.form_closure);
}

TEST(Analytic, HypercubeHasEpsilonOneAndVolume64) {
  // The 64 sign vectors span [-1, 1]^6: facets x_k = +-1 at distance 1, volume 2^6. Each facet
  // holds 32 coplanar wrenches, a stress test for both hull algorithms.
  std::vector<Wrench> w;
  for (int mask = 0; mask < 64; ++mask) {
    Wrench x;
    for (int k = 0; k < 6; ++k) x[k] = (mask >> k) & 1 ? 1.0 : -1.0;
    w.push_back(x);
  }
  expect_epsilon(w, 1.0, 1e-14);
  EXPECT_NEAR(wrench_space_volume(w), 64.0, 1e-12);
}

TEST(Analytic, RegularSimplexHasEpsilonCircumradiusOverSix) {
  // The vertices e_i - (1/7) 1 of the standard simplex in R^7, in an orthonormal basis of the
  // hyperplane sum x = 0, form a regular 6-simplex centred at the origin with circumradius
  // R = sqrt(6/7); a regular n-simplex has inradius R / n. Its volume is sqrt(7) / 6! (the
  // standard simplex conv(e_0 .. e_6)).
  Eigen::Matrix<double, 7, 7> basis = Eigen::Matrix<double, 7, 7>::Identity();
  basis.col(0).setConstant(1.0);
  const Eigen::Matrix<double, 7, 7> q = basis.householderQr().householderQ();
  std::vector<Wrench> w;
  for (int i = 0; i < 7; ++i) {
    const Eigen::Matrix<double, 7, 1> v =
        Eigen::Matrix<double, 7, 1>::Unit(i) - Eigen::Matrix<double, 7, 1>::Constant(1.0 / 7.0);
    w.push_back(q.rightCols<6>().transpose() * v);
  }
  expect_epsilon(w, std::sqrt(6.0 / 7.0) / 6.0, 1e-15);
  EXPECT_NEAR(wrench_space_volume(w), std::sqrt(7.0) / 720.0, 1e-15);
}

TEST(Analytic, ShiftingTheCrossPolytopeMovesItsNearestFacetCloser) {
  // Adding t e_0 to every wrench moves the facet s . x = 1 to s . x = 1 + t s_0: the nearest
  // ones (s_0 = -1) are at (1 - t) / sqrt 6. The volume does not change.
  for (const double t : {0.25, 0.5, 0.9}) {
    const auto w = cross_polytope(t);
    expect_epsilon(w, (1.0 - t) / std::sqrt(6.0), 1e-15);
    EXPECT_NEAR(wrench_space_volume(w), 64.0 / 720.0, 1e-15);
  }
}

TEST(Analytic, OriginOutsideTheShiftedCrossPolytopeGivesZeroButKeepsTheVolume) {
  // With t > 1 the origin is beyond the facets with s_0 = -1: no closure, epsilon 0; the hull
  // is still a full-dimensional cross-polytope of volume 64 / 720.
  const auto w = cross_polytope(1.5);
  QualityScratch scratch;
  const EpsilonResult e = epsilon_quality(w, scratch);
  EXPECT_EQ(e.epsilon, 0.0);
  EXPECT_EQ(e.status, QualityStatus::origin_outside);
  EXPECT_EQ(e.method, EpsilonMethod::closure_test);
  const HullQuality q = hull_quality(w);
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_FALSE(q.form_closure);
  EXPECT_NEAR(q.volume, 64.0 / 720.0, 1e-15);
}

std::vector<Contact> cube_face_contacts(double mu) {
  // The face centres of the cube [-1, 1]^3, inward normals.
  std::vector<Contact> contacts;
  for (int a = 0; a < 3; ++a) {
    for (const double s : {-1.0, 1.0}) {
      const Vec3 p = s * Vec3::Unit(a);
      contacts.push_back(make_contact(p, -p, mu));
    }
  }
  return contacts;
}

TEST(Analytic, CubeFaceCentreContactsHaveEpsilonMuOverRootThree) {
  // Contacts at the face centres p = s e_a of [-1, 1]^3 (equally, the axis points of its
  // inscribed unit sphere), inward normals, 4 friction edges, centre 0, torque scale 1. The
  // tangent basis of +-e_a is made of the other two axes, so the 24 wrenches are
  //   w = (-s e_a + mu t e_b, s t mu eps_abc e_c),  s, t = +-1,  b != a,  c the third axis.
  // Upper bound: every torque is +-mu e_c, so along d* = (0, (1, 1, 1) / sqrt 3) the support is
  // mu / sqrt 3, and epsilon <= mu / sqrt 3.
  // Lower bound: for a unit d = (f, g), the better of the two sign pairs (s, t) with
  // s t = k = sign(eps_abc g_c) gives h(d) >= |f_a - mu k f_b| + mu |g_c| for every ordered pair
  // (a, b). Were h(d) < mu / sqrt 3, then |g_c| < 1 / sqrt 3, and the pairs (a, b), (b, a) (whose
  // k differ in sign) would give (1 + mu^2)(f_a^2 + f_b^2) < 2 delta_c^2, with
  // delta_c = mu (1/sqrt 3 - |g_c|);
  // summing over c: |f|^2 < mu^2 / (1 + mu^2) sum (1/sqrt 3 - |g_c|)^2 <= mu^2 / (1 + mu^2) (1 - |g|^2)
  // = mu^2 / (1 + mu^2) |f|^2 (since 2 sum |g_c| (1/sqrt 3 - |g_c|) >= 0), impossible. So
  // epsilon = mu / sqrt 3 for every mu.
  for (const double mu : {0.1, 0.5, 1.0, 2.0}) {
    const auto w = testing::wrenches(PointWithFriction<4>{}, cube_face_contacts(mu));
    expect_epsilon(w, mu / std::sqrt(3.0), 1e-14);
  }
}

TEST(Analytic, FrictionlessContactsOnASphereNeverReachClosure) {
  // On a sphere about the centre every normal passes through the centre, so every torque
  // (p - c) x n vanishes: the wrenches span at most the 3 force dimensions.
  std::mt19937_64 rng(5);
  std::vector<Contact> contacts;
  for (int i = 0; i < 12; ++i) {
    const Vec3 p = testing::gaussian3(rng).normalized();
    contacts.push_back(make_contact(p, -p, 0.0));
  }
  const auto w = testing::wrenches(PointWithFriction<8>{}, contacts);
  QualityScratch scratch;
  EXPECT_EQ(epsilon_quality(w, scratch).status, QualityStatus::rank_deficient);
  EXPECT_FALSE(is_form_closure(w, scratch));
  EXPECT_EQ(wrench_space_volume(w), 0.0);
}

TEST(Analytic, TwoOpposingPointContactsNeverReachClosureAndHaveNoVolume) {
  // Contacts at +-p with normals -+p: every force is applied on the line through the centre
  // along p, so no wrench has a torque about p (p . (p x f) = 0): the span is 5-D.
  for (const double mu : {0.3, 1.0, 5.0}) {
    const Vec3 p = Vec3(1.0, 2.0, -0.5).normalized();
    const std::vector<Contact> contacts{make_contact(p, -p, mu), make_contact(-p, p, mu)};
    const auto w = testing::wrenches(PointWithFriction<16>{}, contacts);
    QualityScratch scratch;
    const GraspQuality q = grasp_quality(w, scratch, VolumePolicy::always);
    EXPECT_EQ(q.status, QualityStatus::rank_deficient);
    EXPECT_FALSE(q.form_closure);
    EXPECT_EQ(q.epsilon, 0.0);
    EXPECT_EQ(q.volume, 0.0);
  }
}

TEST(Analytic, TwoOpposingSoftFingersResistTorsionAndReachClosure) {
  // The soft fingers add the moment +-mu e2 / r about p, the missing sixth dimension. Each
  // contact's samples average to its normal wrench (n, p x n / r) = (n, 0), and the normals are
  // opposite, so the sum of all wrenches is 0 with every coefficient 1 > 0: with rank 6 the
  // origin is strictly inside. The only torque about p is the torsion, so along d = (0, p) the
  // support is mu e2 / r (r = 1) and epsilon <= mu e2.
  const Vec3 p = Vec3(0.0, 0.0, 1.0);
  const double mu = 1.0;
  SoftFinger<8> model;
  model.torsion_radius = 0.05;
  const std::vector<Contact> contacts{make_contact(p, -p, mu), make_contact(-p, p, mu)};
  const auto w = testing::wrenches(model, contacts);
  QualityScratch scratch;
  const GraspQuality q = grasp_quality(w, scratch, VolumePolicy::always);
  EXPECT_EQ(q.status, QualityStatus::ok);
  EXPECT_TRUE(q.form_closure);
  EXPECT_GT(q.epsilon, 0.0);
  EXPECT_LE(q.epsilon, mu * model.torsion_radius * (1.0 + 1e-12));
  EXPECT_GT(q.volume, 0.0);
  EXPECT_NEAR(epsilon_quality(w, scratch).epsilon, q.epsilon, 1e-12);
}

}  // namespace
}  // namespace graspdb
