// Specification of how epsilon and volume respond to changes of the grasp: rigid motions,
// extra contacts, more friction, the torque scale, the number of cone edges, scaling and
// reordering of the wrenches.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "graspdb/quality/epsilon.hpp"
#include "graspdb/quality/volume.hpp"
#include "quality_support.hpp"

namespace graspdb {
namespace {

std::vector<Contact> closure_grasp(std::mt19937_64& rng, int contacts, double mu) {
  while (true) {
    auto c = testing::sphere_grasp(rng, contacts, mu);
    if (epsilon_quality(testing::wrenches(PointWithFriction<8>{}, c)) > 0.02) return c;
  }
}

TEST(Invariants, ScalingTheWrenchesScalesEpsilonLinearlyAndVolumeBySixthPower) {
  // s H is the hull of the s w_i: distances scale by s, 6-D volumes by s^6.
  std::mt19937_64 rng(1);
  const auto w = testing::wrenches(PointWithFriction<8>{}, closure_grasp(rng, 4, 0.7));
  const double e = epsilon_quality(w), v = wrench_space_volume(w);
  for (const double s : {1e-4, 0.5, 3.0, 1e5}) {
    auto scaled = w;
    for (Wrench& x : scaled) x *= s;
    EXPECT_NEAR(epsilon_quality(scaled), s * e, 1e-12 * s * e);
    EXPECT_NEAR(wrench_space_volume(scaled), std::pow(s, 6) * v, 1e-10 * std::pow(s, 6) * v);
  }
}

TEST(Invariants, OrderOfTheWrenchesDoesNotMatter) {
  std::mt19937_64 rng(2);
  auto w = testing::wrenches(PointWithFriction<8>{}, closure_grasp(rng, 4, 0.6));
  const double e = epsilon_quality(w), v = wrench_space_volume(w);
  for (int i = 0; i < 5; ++i) {
    std::shuffle(w.begin(), w.end(), rng);
    EXPECT_NEAR(epsilon_quality(w), e, 1e-13);
    EXPECT_NEAR(wrench_space_volume(w), v, 1e-12 * v);
  }
}

TEST(Invariants, RigidMotionWithFramesCarriedAlongChangesNothing) {
  // x -> R x + t applied to points, normals, frames and centre maps every wrench (f, tau) to
  // (R f, R tau): an orthogonal map of R^6, which preserves distances and volumes.
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const auto contacts = closure_grasp(rng, 4, 0.8);
    const WrenchFrame frame{Vec3(0.1, 0.0, -0.1), 1.2};
    const Mat3 rot = Quat(testing::gaussian3(rng).x(), 0.3, -0.7, 0.2).normalized().toRotationMatrix();
    const Vec3 t(2.0, -1.0, 0.5);
    auto moved = contacts;
    for (Contact& c : moved) {
      c.point = rot * c.point + t;
      c.normal = rot * c.normal;
      c.frame = rot * c.frame;
    }
    const WrenchFrame moved_frame{rot * frame.center + t, frame.torque_scale};
    const auto w = testing::wrenches(PointWithFriction<8>{}, contacts, frame);
    const auto wm = testing::wrenches(PointWithFriction<8>{}, moved, moved_frame);
    EXPECT_NEAR(epsilon_quality(wm), epsilon_quality(w), 1e-12);
    EXPECT_NEAR(wrench_space_volume(wm), wrench_space_volume(w), 1e-10);
  }
}

TEST(Invariants, RigidMotionWithGraspItFramesConvergesAsEdgesMultiply) {
  // GraspIt!'s tangent basis is tied to the object frame's x axis, so after a rotation the
  // edges sit at other angles of the cone. Both discretisations lie between the cone scaled by
  // cos(pi / m) and the cone itself, so the difference shrinks like (pi / m)^2.
  std::mt19937_64 rng(4);
  const auto contacts = closure_grasp(rng, 4, 0.8);
  const Mat3 rot = Quat(0.9, 0.3, -0.2, 0.25).normalized().toRotationMatrix();
  std::vector<Contact> moved;
  for (const Contact& c : contacts) moved.push_back(make_contact(rot * c.point, rot * c.normal, c.mu));
  const double d8 = std::abs(epsilon_quality(testing::wrenches(PointWithFriction<8>{}, moved)) -
                             epsilon_quality(testing::wrenches(PointWithFriction<8>{}, contacts)));
  const double e64 = epsilon_quality(testing::wrenches(PointWithFriction<64>{}, contacts));
  const double d64 =
      std::abs(epsilon_quality(testing::wrenches(PointWithFriction<64>{}, moved)) - e64);
  EXPECT_LT(d64, 2e-3 * e64);
  EXPECT_LT(d64, d8);
  const double v = wrench_space_volume(testing::wrenches(PointWithFriction<32>{}, contacts));
  const double vm = wrench_space_volume(testing::wrenches(PointWithFriction<32>{}, moved));
  EXPECT_LT(std::abs(vm - v), 2e-2 * v);
}

TEST(Invariants, AddingAContactNeverLowersEpsilon) {
  // The new hull contains the old one, so it contains the old inscribed ball.
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    auto contacts = testing::sphere_grasp(rng, 3, 0.6);
    double before = epsilon_quality(testing::wrenches(PointWithFriction<8>{}, contacts));
    for (int extra = 0; extra < 3; ++extra) {
      contacts.push_back(testing::sphere_grasp(rng, 1, 0.6)[0]);
      const double after = epsilon_quality(testing::wrenches(PointWithFriction<8>{}, contacts));
      EXPECT_GE(after, before * (1.0 - 1e-12));
      before = after;
    }
  }
}

TEST(Invariants, MoreFrictionNeverLowersEpsilon) {
  // An edge is linear in mu: w(mu) = (mu / mu') w(mu') + (1 - mu / mu') w(0) for mu < mu', and
  // w(0), the normal wrench, is the mean of the edges at mu'. So every edge at mu is in the
  // hull of the edges at mu', and the hull can only grow with mu.
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 30; ++trial) {
    auto contacts = testing::sphere_grasp(rng, 4, 0.1);
    double before = 0.0;
    for (const double mu : {0.1, 0.2, 0.4, 0.8, 1.6}) {
      for (Contact& c : contacts) c.mu = mu;
      const double e = epsilon_quality(testing::wrenches(SoftFinger<8>{}, contacts));
      EXPECT_GE(e, before * (1.0 - 1e-12)) << mu;
      before = e;
    }
  }
}

TEST(Invariants, TorqueScaleScalesVolumeByItsCubeAndBoundsEpsilon) {
  // Changing r to r' multiplies every torque by k = r / r': the linear map diag(1, 1, 1, k, k, k)
  // of determinant k^3. Volumes scale by k^3 exactly; the map stretches every direction by a
  // factor between min(1, k) and max(1, k), and so does the inscribed radius.
  std::mt19937_64 rng(7);
  const auto contacts = closure_grasp(rng, 4, 0.7);
  const auto w = testing::wrenches(PointWithFriction<8>{}, contacts, WrenchFrame{Vec3::Zero(), 1.0});
  const double e = epsilon_quality(w), v = wrench_space_volume(w);
  for (const double r : {0.5, 2.0, 10.0}) {
    const double k = 1.0 / r;
    const auto wr = testing::wrenches(PointWithFriction<8>{}, contacts, WrenchFrame{Vec3::Zero(), r});
    EXPECT_NEAR(wrench_space_volume(wr), k * k * k * v, 1e-10 * k * k * k * v);
    const double er = epsilon_quality(wr);
    EXPECT_GE(er, std::min(1.0, k) * e * (1.0 - 1e-12));
    EXPECT_LE(er, std::max(1.0, k) * e * (1.0 + 1e-12));
  }
}

TEST(Invariants, DoublingTheConeEdgesConverges) {
  // Edges at 2 pi j / m are among those at 2 pi j / 2m, so epsilon never drops as m doubles.
  // The m-gon cone holds the circular cone of friction mu cos(pi / m), whose generators are
  // c w + (1 - c) w0 (c = cos(pi / m), w0 the contact's normal wrench): they are within
  // (1 - c) D of the true generators, D = max |w - w0|, and epsilon is 1-Lipschitz in the
  // Hausdorff distance, so 0 <= eps_64 - eps_m <= eps_true - eps_m <= (1 - cos(pi / m)) D: the
  // gap shrinks about fourfold per doubling.
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    const auto contacts = closure_grasp(rng, 3, 0.6);
    const double e[] = {epsilon_quality(testing::wrenches(PointWithFriction<4>{}, contacts)),
                        epsilon_quality(testing::wrenches(PointWithFriction<8>{}, contacts)),
                        epsilon_quality(testing::wrenches(PointWithFriction<16>{}, contacts)),
                        epsilon_quality(testing::wrenches(PointWithFriction<32>{}, contacts)),
                        epsilon_quality(testing::wrenches(PointWithFriction<64>{}, contacts))};
    for (int i = 1; i < 5; ++i) EXPECT_GE(e[i], e[i - 1] * (1.0 - 1e-12));
    const auto w = testing::wrenches(PointWithFriction<16>{}, contacts);
    double spread = 0.0;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      Wrench mean = Wrench::Zero();
      for (std::size_t j = 0; j < 16; ++j) mean += w[16 * i + j] / 16.0;
      for (std::size_t j = 0; j < 16; ++j) spread = std::max(spread, (w[16 * i + j] - mean).norm());
    }
    for (int i = 0; i < 4; ++i) {
      const double m = 4 << i;
      EXPECT_LE(e[4] - e[i], (1.0 - std::cos(std::numbers::pi / m)) * spread) << m;
    }
  }
}

}  // namespace
}  // namespace graspdb
