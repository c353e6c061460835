// Specification of the contact models: one battery of properties every ContactModel must
// have (instantiated for each model), then what is particular to the point contact with
// friction and to the soft finger.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/contact/soft_finger.hpp"
#include "graspdb/contact/wrenches.hpp"

namespace graspdb {
namespace {

template <ContactModel M>
std::vector<Wrench> wrenches_of(const M& model, const Contact& c, const WrenchFrame& frame) {
  std::vector<Wrench> out(M::wrench_count);
  model.wrenches(c, frame, std::span<Wrench, M::wrench_count>(out.data(), M::wrench_count));
  return out;
}

// Draws in a fixed order, so the sequences do not depend on argument evaluation order.
Eigen::Vector4d gaussian4(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  Eigen::Vector4d v;
  for (int k = 0; k < 4; ++k) v[k] = gauss(rng);
  return v;
}

Contact some_contact(std::mt19937_64& rng, double mu) {
  const Vec3 p = gaussian4(rng).head<3>();
  const Vec3 n = gaussian4(rng).head<3>();
  return make_contact(p, n, mu);
}

Mat3 some_rotation(std::mt19937_64& rng) {
  const Eigen::Vector4d q = gaussian4(rng);
  return Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

// The moment about the normal that a wrench carries beyond (p - c) x f: m_n = r tau . n - that.
double torsion_of(const Wrench& w, const Contact& c, const WrenchFrame& frame) {
  const Vec3 f = w.head<3>();
  const Vec3 extra = frame.torque_scale * w.tail<3>() - (c.point - frame.center).cross(f);
  return extra.dot(c.normal);
}

template <typename M>
class EveryContactModel : public ::testing::Test {};

using Models = ::testing::Types<PointWithFriction<3>, PointWithFriction<8>, PointWithFriction<16>,
                                SoftFinger<4>, SoftFinger<8>, SoftFinger<16>>;
TYPED_TEST_SUITE(EveryContactModel, Models);

TYPED_TEST(EveryContactModel, EveryForceHasUnitNormalComponentInsideTheCone) {
  std::mt19937_64 rng(1);
  const TypeParam model;
  for (int i = 0; i < 50; ++i) {
    const Contact c = some_contact(rng, 0.1 + 0.05 * i);
    for (const Wrench& w : wrenches_of(model, c, WrenchFrame{})) {
      const Vec3 f = w.head<3>();
      EXPECT_NEAR(f.dot(c.normal), 1.0, 1e-14);
      EXPECT_LE((f - c.normal).norm(), c.mu * (1.0 + 1e-14));
    }
  }
}

TYPED_TEST(EveryContactModel, TorqueIsTheArmCrossTheForceDividedByTheScalePlusTorsionOnly) {
  // r tau - (p - c) x f must be a pure moment about the normal (zero for point contacts).
  std::mt19937_64 rng(2);
  const TypeParam model;
  const WrenchFrame frame{Vec3(0.1, -0.2, 0.3), 0.7};
  for (int i = 0; i < 50; ++i) {
    const Contact c = some_contact(rng, 0.8);
    for (const Wrench& w : wrenches_of(model, c, frame)) {
      const Vec3 extra =
          frame.torque_scale * w.tail<3>() - (c.point - frame.center).cross(Vec3(w.head<3>()));
      EXPECT_LT(extra.cross(c.normal).norm(), 1e-13);
    }
  }
}

TYPED_TEST(EveryContactModel, MeanWrenchIsTheWrenchOfThePureNormalForce) {
  // The samples are symmetric about the normal (cosines and sines of 2 pi j / N sum to 0, the
  // +-45 degree rings and the poles cancel), so their mean is (n, (p - c) x n / r).
  std::mt19937_64 rng(3);
  const TypeParam model;
  const WrenchFrame frame{Vec3(1, 2, 3), 2.5};
  for (int i = 0; i < 20; ++i) {
    const Contact c = some_contact(rng, 0.6);
    Wrench mean = Wrench::Zero();
    const auto ws = wrenches_of(model, c, frame);
    for (const Wrench& w : ws) mean += w / static_cast<double>(ws.size());
    Wrench normal;
    normal << c.normal, (c.point - frame.center).cross(c.normal) / frame.torque_scale;
    EXPECT_LT((mean - normal).norm(), 1e-13);
  }
}

TYPED_TEST(EveryContactModel, FrictionlessContactPushesOnlyAlongTheNormal) {
  std::mt19937_64 rng(4);
  const TypeParam model;
  const Contact c = some_contact(rng, 0.0);
  for (const Wrench& w : wrenches_of(model, c, WrenchFrame{})) {
    EXPECT_TRUE(w.head<3>().isApprox(c.normal, 1e-15));
    EXPECT_LT((w.tail<3>() - c.point.cross(c.normal)).norm(), 1e-15);
  }
}

TYPED_TEST(EveryContactModel, RigidMotionOfContactAndCentreRotatesEveryWrench) {
  // Moving point, normal, frame and centre by x -> R x + t maps f to R f and the torque
  // (p - c) x f to R ((p - c) x f), because cross products commute with rotations.
  std::mt19937_64 rng(5);
  const TypeParam model;
  for (int i = 0; i < 20; ++i) {
    const Contact c = some_contact(rng, 0.7);
    const Mat3 rot = some_rotation(rng);
    const Vec3 t(0.3, -1.0, 2.0);
    Contact moved = c;
    moved.point = rot * c.point + t;
    moved.normal = rot * c.normal;
    moved.frame = rot * c.frame;
    const WrenchFrame frame{Vec3(0.2, 0.1, 0.0), 1.3};
    const WrenchFrame moved_frame{rot * frame.center + t, frame.torque_scale};
    const std::vector<Wrench> before = wrenches_of(model, c, frame);
    const std::vector<Wrench> after = wrenches_of(model, moved, moved_frame);
    for (std::size_t j = 0; j < before.size(); ++j) {
      EXPECT_LT((after[j].head<3>() - rot * before[j].head<3>()).norm(), 1e-13);
      EXPECT_LT((after[j].tail<3>() - rot * before[j].tail<3>()).norm(), 1e-13);
    }
  }
}

TYPED_TEST(EveryContactModel, TorqueScaleDividesTheTorquePartOnly) {
  std::mt19937_64 rng(6);
  const TypeParam model;
  const Contact c = some_contact(rng, 0.5);
  const std::vector<Wrench> unit = wrenches_of(model, c, WrenchFrame{Vec3::Zero(), 1.0});
  const std::vector<Wrench> scaled = wrenches_of(model, c, WrenchFrame{Vec3::Zero(), 4.0});
  for (std::size_t j = 0; j < unit.size(); ++j) {
    EXPECT_EQ(scaled[j].head<3>(), unit[j].head<3>());
    EXPECT_LT((scaled[j].tail<3>() - unit[j].tail<3>() / 4.0).norm(), 1e-15);
  }
}

TYPED_TEST(EveryContactModel, AppendWrenchesLaysOutContactAfterContact) {
  std::mt19937_64 rng(7);
  const TypeParam model;
  const std::vector<Contact> contacts{some_contact(rng, 0.3), some_contact(rng, 0.9)};
  std::vector<Wrench> out{Wrench::Ones()};
  append_wrenches(model, std::span<const Contact>(contacts), WrenchFrame{}, out);
  ASSERT_EQ(out.size(), 1 + 2 * TypeParam::wrench_count);
  EXPECT_EQ(out[0], Wrench::Ones());
  const auto second = wrenches_of(model, contacts[1], WrenchFrame{});
  for (std::size_t j = 0; j < TypeParam::wrench_count; ++j) {
    EXPECT_EQ(out[1 + TypeParam::wrench_count + j], second[j]);
  }
  EXPECT_EQ(contact_wrenches(model, std::span<const Contact>(contacts), WrenchFrame{}).size(),
            2 * TypeParam::wrench_count);
}

TEST(PointWithFriction, EdgesAreTheConeGeneratorsAtEqualAngles) {
  // n = z: u = (0, 1, 0), v = (-1, 0, 0) (contact_frame), so with 4 edges at 0, 90, 180, 270
  // degrees f_j = n + mu (cos t_j u + sin t_j v) = (0, mu, 1), (-mu, 0, 1), (0, -mu, 1),
  // (mu, 0, 1). The point (1, 0, 0) gives torques p x f = (0, -1, mu), (0, -1, 0), (0, -1, -mu),
  // (0, -1, 0).
  const double mu = 0.5;
  const Contact c = make_contact(Vec3(1, 0, 0), Vec3::UnitZ(), mu);
  const auto w = wrenches_of(PointWithFriction<4>{}, c, WrenchFrame{});
  const Vec3 forces[4] = {{0, mu, 1}, {-mu, 0, 1}, {0, -mu, 1}, {mu, 0, 1}};
  const Vec3 torques[4] = {{0, -1, mu}, {0, -1, 0}, {0, -1, -mu}, {0, -1, 0}};
  for (int j = 0; j < 4; ++j) {
    EXPECT_LT((w[static_cast<std::size_t>(j)].head<3>() - forces[j]).norm(), 1e-15) << j;
    EXPECT_LT((w[static_cast<std::size_t>(j)].tail<3>() - torques[j]).norm(), 1e-15) << j;
  }
}

TEST(PointWithFriction, EveryEdgeLiesOnTheConeBoundary) {
  std::mt19937_64 rng(8);
  const Contact c = some_contact(rng, 0.4);
  for (const Wrench& w : wrenches_of(PointWithFriction<8>{}, c, WrenchFrame{})) {
    EXPECT_NEAR((w.head<3>() - c.normal).norm(), 0.4, 1e-15);
  }
}

TEST(SoftFinger, EightEdgesGiveGraspItsTwentySamples) {
  EXPECT_EQ(SoftFinger<8>::wrench_count, 20u);  // 1 + 5 + 8 + 5 + 1
  EXPECT_EQ(SoftFinger<16>::wrench_count, 38u);  // 1 + 10 + 16 + 10 + 1
}

TEST(SoftFinger, SamplesLieOnTheFrictionEllipsoid) {
  // (f_t / mu)^2 + (m_n / (mu e2))^2 = 1 for every sample.
  std::mt19937_64 rng(9);
  SoftFinger<8> model;
  model.torsion_radius = 0.01;
  const WrenchFrame frame{Vec3(0.1, 0.0, 0.0), 0.5};
  const Contact c = some_contact(rng, 0.7);
  for (const Wrench& w : wrenches_of(model, c, frame)) {
    const double ft = (w.head<3>() - c.normal).norm() / c.mu;
    const double mn = torsion_of(w, c, frame) / (c.mu * model.torsion_radius);
    EXPECT_NEAR(ft * ft + mn * mn, 1.0, 1e-12);
  }
}

TEST(SoftFinger, PolesArePureTorsionAndTheEquatorIsThePointContact) {
  std::mt19937_64 rng(10);
  SoftFinger<8> model;
  model.torsion_radius = 0.02;
  const WrenchFrame frame{Vec3::Zero(), 2.0};
  const Contact c = some_contact(rng, 0.5);
  const auto soft = wrenches_of(model, c, frame);
  const auto point = wrenches_of(PointWithFriction<8>{}, c, frame);
  for (std::size_t j = 0; j < 8; ++j) EXPECT_LT((soft[j] - point[j]).norm(), 1e-15);
  // The last two: f = n and a moment +-mu e2 about n, i.e. +-0.5 * 0.02 = 0.01 N m.
  for (std::size_t j = 18; j < 20; ++j) {
    EXPECT_TRUE(soft[j].head<3>().isApprox(c.normal, 1e-15));
    EXPECT_NEAR(std::abs(torsion_of(soft[j], c, frame)), 0.01, 1e-15);
  }
}

TEST(SoftFinger, MattressModelMatchesTheHandComputation) {
  // r1 = r2 = 0.02 m, E = 1.5e6 Pa, F = 5 N, h = 3e-3 m:
  // delta = sqrt(5 * 3e-3 / (1.5e6 * pi * 0.02)) = 3.98942e-4 m,
  // a = b = sqrt(2 * delta * 0.02) = 3.99471e-3 m, e2 = 8 sqrt(a b) / 15 = 2.13051e-3 m.
  EXPECT_NEAR(mattress_torsion_radius(0.02, 0.02, 1.5e6), 2.13051e-3, 1e-8);
}

TEST(SoftFinger, MattressRadiusScalesAsTheQuarterPowers) {
  // delta ~ (F h / E)^(1/2) r^(-1/2) and a = sqrt(2 delta r), so e2 ~ (F h / E)^(1/4) r^(1/4).
  const double e2 = mattress_torsion_radius(0.01, 0.01, 1e6);
  EXPECT_NEAR(mattress_torsion_radius(0.01, 0.01, 16e6), e2 / 2.0, 1e-15);
  EXPECT_NEAR(mattress_torsion_radius(0.16, 0.16, 1e6), 2.0 * e2, 1e-15);
  EXPECT_NEAR(mattress_torsion_radius(0.01, 0.01, 1e6, 80.0), 2.0 * e2, 1e-15);
}

}  // namespace
}  // namespace graspdb
