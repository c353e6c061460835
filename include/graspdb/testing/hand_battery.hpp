#pragma once
/// \file
/// The hand battery: a GoogleTest suite that every hand policy passes, run on your own hand
/// with one macro (after manif's common tester):
///
///     #include <graspdb/testing/hand_battery.hpp>
///     #include "my_hand.hpp"
///     GRASPDB_HAND_BATTERY(MyHand, my::MyHand<graspdb::Rubber>);
///
/// in a test source linked with `graspdb::graspdb` and `GTest::gtest_main`. The macro takes a
/// name for the instantiation and one or more hand policies (`HandModel`); each test is named
/// `<name>/HandBattery/<hand name>.<behaviour>`. It checks what the planners take for granted:
///
/// - `OpenPosturesAreFreeOfSelfCollision`: at the open posture (`open_posture`) and the
///   zero posture, when it is open too, no two links that `Hand::collision_pairs()` lists
///   overlap.
/// - `ChainsAreContiguousInAnyPosture`: in random postures within the DOF limits every link
///   touches or overlaps the link before it in its chain (the palm for a chain's first link),
///   within 0.1 mm or the policy's `chain_gap_tolerance`, so no finger floats free of the hand.
/// - `EigengraspsRoundTripInsideTheLimits`: from the origin every eigengrasp moves the
///   posture within the limits (by amplitudes of 1 % to 100 % of its `Hand::amplitude_range`
///   either way), postures map back to their amplitudes, and the projection of any posture is
///   its least-squares one.
/// - `PosturesRespectTheLimits`: the origin lies within the DOF limits, postures within them
///   give joint values within the joint limits, clamping and eigengrasps keep any input within
///   them, and so does closing the hand.
/// - `AutograspAgreesWithTheFixedStepClosure`: closed on a sphere from several starts,
///   `autograsp` stops in the posture where GraspIt!'s fixed-step closure
///   (`autograsp_stepped`) stops, to within two of its steps, and leaves the hand free of the
///   object and of itself.
/// - `ContactsLieOnTheSurfaceWithInwardNormals`: every contact of those grasps lies on the
///   sphere's surface, its unit normal pointing into the sphere, with its link's friction.
/// - `FindsAFormClosureGraspOfASphere`: some start among the battery's (see
///   `sphere_starts`) develops (`develop_grasp`) into a form-closure grasp that does not
///   interpenetrate the sphere.
///
/// - `JointsHaveUniqueNames`: every joint has a name (`JointSpec::name`), no two the same,
///   so exports (a MoveIt grasp's `joint_names`) can name each joint value.
///
/// The spheres are sized to the hand: their radii are fractions of `hand_reach`, so the
/// battery runs unchanged on hands of any size. Each test takes well under a second on the
/// shipped hands.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/collision/closest_point.hpp"
#include "graspdb/collision/shape_pair.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/develop_grasp.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/quality/grasp_quality.hpp"
#include "graspdb/testing/autograsp_stepped.hpp"

namespace graspdb::hand_battery {

/// The open posture: the eigengrasp origin with every DOF that autograsp moves at the limit
/// it opens toward (the lower limit for a positive velocity factor, the upper for a negative
/// one); DOFs autograsp leaves alone (a Barrett spread) keep their origin values.
template <HandModel H>
typename Hand<H>::Dofs open_posture(const Hand<H>& hand) {
  typename Hand<H>::Dofs q = hand.eigengrasp_origin();
  for (int d = 0; d < Hand<H>::dof; ++d) {
    if (hand.velocity()[d] > 0.0) q[d] = hand.lower()[d];
    if (hand.velocity()[d] < 0.0) q[d] = hand.upper()[d];
  }
  return q;
}

/// Link poses in the palm frame at DOFs `q`.
template <HandModel H>
typename Hand<H>::LinkPoses link_poses(const Hand<H>& hand, const typename Hand<H>::Dofs& q) {
  typename Hand<H>::LinkPoses poses;
  hand.forward_kinematics(hand.joint_values(q), poses);
  return poses;
}

/// The smallest gap (m) between any shape of link k and any shape of link m at `poses`
/// (`shape_gap`: negative when they overlap).
template <HandModel H>
double link_gap(const Hand<H>& hand, const typename Hand<H>::LinkPoses& poses, int k, int m) {
  double gap = std::numeric_limits<double>::infinity();
  const auto [first_k, last_k] = hand.link_shapes(k);
  const auto [first_m, last_m] = hand.link_shapes(m);
  for (int a = first_k; a < last_k; ++a) {
    const PlacedShape& sa = hand.shapes()[static_cast<std::size_t>(a)];
    for (int b = first_m; b < last_m; ++b) {
      const PlacedShape& sb = hand.shapes()[static_cast<std::size_t>(b)];
      const Pose pose_a = poses[static_cast<std::size_t>(k)] * sa.offset;
      const Pose pose_b = poses[static_cast<std::size_t>(m)] * sb.offset;
      gap = std::min(gap, shape_gap(sa.shape, pose_a, sb.shape, pose_b));
    }
  }
  return gap;
}

/// The link before link k in its chain (links are listed after the links that carry them),
/// or the palm (0) for a chain's first link.
template <HandModel H>
int predecessor(const Hand<H>& hand, int k) {
  int before = 0;
  for (int m = 1; m < k; ++m) {
    if (hand.link(m).chain == hand.link(k).chain) before = m;
  }
  return before;
}

/// The postures a hand is expected to be free of self-collision in: the open posture, and the
/// zero posture (clamped into the limits) when it is open too, every closing DOF in the open
/// half of its range (a parallel jaw's zero is often its closed end, where its fingers meet).
template <HandModel H>
std::vector<typename Hand<H>::Dofs> open_postures(const Hand<H>& hand) {
  std::vector<typename Hand<H>::Dofs> out{open_posture(hand)};
  const typename Hand<H>::Dofs zero = hand.clamp(Hand<H>::Dofs::Zero());
  bool open = true;
  for (int d = 0; d < Hand<H>::dof; ++d) {
    const double middle = 0.5 * (hand.lower()[d] + hand.upper()[d]);
    if (hand.velocity()[d] > 0.0 && zero[d] > middle) open = false;
    if (hand.velocity()[d] < 0.0 && zero[d] < middle) open = false;
  }
  if (open) out.push_back(zero);
  return out;
}

/// How far (m) a link may stand off the link before it in its chain: the policy's
/// `chain_gap_tolerance` when it names one (a hand generated from a URDF whose collision bodies
/// leave gaps between consecutive links), else 0.1 mm, the contact threshold.
template <HandModel H>
constexpr double chain_gap_tolerance() noexcept {
  if constexpr (requires { H::chain_gap_tolerance; }) {
    return H::chain_gap_tolerance;
  } else {
    return 1e-4;
  }
}

/// Whether no two links that `Hand::collision_pairs()` lists overlap at DOFs `q`.
template <HandModel H>
bool free_of_self_collision(const Hand<H>& hand, const typename Hand<H>::Dofs& q) {
  const auto poses = link_poses(hand, q);
  for (const auto& [k, m] : hand.collision_pairs()) {
    if (!(link_gap(hand, poses, k, m) > 0.0)) return false;
  }
  return true;
}

/// `count` postures drawn uniformly within the DOF limits (seeded, so the same every run),
/// after the lower and upper limits, the eigengrasp origin and the `open_postures`.
template <HandModel H>
std::vector<typename Hand<H>::Dofs> postures(const Hand<H>& hand, int count, std::uint64_t seed) {
  std::vector<typename Hand<H>::Dofs> out{hand.lower(), hand.upper(), hand.eigengrasp_origin()};
  for (const auto& q : open_postures(hand)) out.push_back(q);
  Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    typename Hand<H>::Dofs q;
    for (int d = 0; d < Hand<H>::dof; ++d) q[d] = rng.uniform(hand.lower()[d], hand.upper()[d]);
    out.push_back(q);
  }
  return out;
}

/// The hand's size (m): the largest distance from the approach frame's origin to a point of a
/// link (bounded by the link's radius) at the eigengrasp origin or the open posture.
template <HandModel H>
double hand_reach(const Hand<H>& hand) {
  const Pose to_approach = hand.approach_frame().inverse(Eigen::Isometry);
  double reach = 0.0;
  for (const auto& q : {hand.eigengrasp_origin(), open_posture(hand)}) {
    const auto poses = link_poses(hand, q);
    for (int k = 0; k < Hand<H>::link_count; ++k) {
      const Vec3 origin = to_approach * poses[static_cast<std::size_t>(k)].translation();
      reach = std::max(reach, origin.norm() + hand.link_radius(k));
    }
  }
  return reach;
}

/// The spheres the battery grasps, as fractions of `hand_reach`: triangulated finely enough
/// (1,280 triangles) that a contact normal is within a few degrees of the radial direction.
inline constexpr std::array<double, 3> sphere_fractions{0.25, 0.35, 0.45};

/// A sphere of radius `radius` (m) centred at the origin.
inline Object sphere(double radius) { return Object(make_icosphere(radius, 3), "sphere"); }

/// A start facing a sphere of radius `radius` centred at the origin, from `standoff` metres
/// away along -z (the approach frame's z axis pointing at the centre), the approach axis
/// shifted by `offset` (approach frame x and y, m), the hand at DOFs `q`.
template <HandModel H>
HandState<H> facing_sphere(const Hand<H>& hand, double standoff, const Eigen::Vector2d& offset,
                           const typename Hand<H>::Dofs& q) {
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
  pose.translation() = pose.linear() * Vec3(offset.x(), offset.y(), -standoff);
  return HandState<H>::at(hand, pose, q);
}

/// One start of the battery's grasps: a sphere and a placement of the hand.
template <HandModel H>
struct SphereStart {
  /// Which of `sphere_fractions` sized the sphere, and its radius (m).
  std::size_t sphere = 0;
  double radius = 0.0;
  /// Whether the approach axis passes through the sphere's centre.
  bool centred = false;
  HandState<H> state;
};

/// The starts the battery develops on spheres, in the order it tries them: for each sphere
/// (smallest first), the open posture and then the eigengrasp origin (when it is free of
/// self-collision), each with the approach axis through the centre and then shifted by a
/// fifth of the radius along the approach frame's x and y axes. Every start is clear of its
/// sphere.
template <HandModel H>
std::vector<SphereStart<H>> sphere_starts(const Hand<H>& hand) {
  const double reach = hand_reach(hand);
  std::vector<typename Hand<H>::Dofs> shapes{open_posture(hand)};
  if (free_of_self_collision(hand, hand.eigengrasp_origin())) {
    shapes.push_back(hand.eigengrasp_origin());
  }
  std::vector<SphereStart<H>> starts;
  for (std::size_t s = 0; s < sphere_fractions.size(); ++s) {
    const double radius = sphere_fractions[s] * reach;
    for (const auto& q : shapes) {
      for (const Eigen::Vector2d& shift : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.2, 0.0),
                                           Eigen::Vector2d(0.0, 0.2)}) {
        starts.push_back({s, radius, shift.isZero(),
                          facing_sphere(hand, radius + 1.5 * reach, radius * shift, q)});
      }
    }
  }
  return starts;
}

/// The settings the battery develops its grasps with: an approach long enough to reach the
/// sphere from any start, and no volume quality (a Qhull hull the checks do not need).
template <HandModel H>
DevelopOptions develop_options(const Hand<H>& hand) {
  DevelopOptions options;
  options.approach_distance = 3.0 * hand_reach(hand);
  options.volume = VolumePolicy::skip;
  return options;
}

/// The largest joint motion (rad or m) of two of GraspIt!'s fixed autograsp steps: each step
/// moves a DOF by its velocity factor times 0.01 and a joint by its ratio times that.
template <HandModel H>
double two_fixed_steps(const Hand<H>& hand) {
  double fastest = 0.0;
  for (int j = 0; j < Hand<H>::joint_count; ++j) {
    if (!hand.follows_dof(j)) continue;
    fastest = std::max(fastest, std::abs(hand.joint(j).ratio * hand.velocity()[hand.joint(j).dof]));
  }
  return 2.0 * SteppedAutograspOptions{}.step * fastest;
}

/// The test names' hand part: the policy's name with '-' as '_'.
struct HandNames {
  template <class H>
  static std::string GetName(int) {
    std::string name(H::name);
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
  }
};

}  // namespace graspdb::hand_battery

/// The battery's fixture: the hand, built once per test.
template <class H>
class HandBattery : public ::testing::Test {
  static_assert(graspdb::HandModel<H>, "the hand battery runs on hand policies (HandModel)");

 protected:
  const graspdb::Hand<H> hand_;
  graspdb::HandScratch<H> scratch_;
};

TYPED_TEST_SUITE_P(HandBattery);

TYPED_TEST_P(HandBattery, OpenPosturesAreFreeOfSelfCollision) {
  namespace battery = graspdb::hand_battery;
  const auto& hand = this->hand_;
  for (const auto& q : battery::open_postures(hand)) {
    const auto poses = battery::link_poses(hand, q);
    for (const auto& [k, m] : hand.collision_pairs()) {
      EXPECT_GT(battery::link_gap(hand, poses, k, m), 0.0)
          << hand.link(k).name << " and " << hand.link(m).name << " at DOFs " << q.transpose();
    }
  }
}

TYPED_TEST_P(HandBattery, ChainsAreContiguousInAnyPosture) {
  namespace battery = graspdb::hand_battery;
  const auto& hand = this->hand_;
  constexpr int links = graspdb::Hand<TypeParam>::link_count;
  for (const auto& q : battery::postures(hand, 40, 7)) {
    const auto poses = battery::link_poses(hand, q);
    for (int k = 1; k < links; ++k) {
      const int before = battery::predecessor(hand, k);
      EXPECT_LE(battery::link_gap(hand, poses, before, k), battery::chain_gap_tolerance<TypeParam>())
          << hand.link(before).name << " and " << hand.link(k).name << " at DOFs " << q.transpose();
    }
  }
}

TYPED_TEST_P(HandBattery, EigengraspsRoundTripInsideTheLimits) {
  namespace battery = graspdb::hand_battery;
  using Amplitudes = typename graspdb::Hand<TypeParam>::Amplitudes;
  using Dofs = typename graspdb::Hand<TypeParam>::Dofs;
  const auto& hand = this->hand_;
  constexpr int dims = graspdb::Hand<TypeParam>::eigengrasp_dim;
  const auto& basis = hand.eigengrasp_basis();
  const auto inside = [&](const Amplitudes& a) {
    const Dofs raw = hand.eigengrasp_origin() + basis * a;
    return hand.clamp(raw) == raw;
  };
  // Every eigengrasp moves the origin within the limits, one way or the other, and the
  // postures on the way map back to their amplitudes.
  for (int e = 0; e < dims; ++e) {
    int inside_steps = 0;
    const graspdb::AmplitudeRange& range = hand.amplitude_range(e);
    for (const double t : {0.01, -0.01, 0.05, -0.05, 0.2, -0.2, 0.5, -0.5, 1.0, -1.0}) {
      const Amplitudes a = t * (t > 0.0 ? range.upper : -range.lower) * Amplitudes::Unit(e);
      if (a.isZero() || !inside(a)) continue;
      ++inside_steps;
      const Dofs q = graspdb::eigengrasp_to_dofs(hand, a);
      EXPECT_LT((graspdb::dofs_to_eigengrasp(hand, q) - a).norm(), 1e-12)
          << "eigengrasp " << e << " amplitude " << a[e];
    }
    EXPECT_GT(inside_steps, 0) << "eigengrasp " << e << " leaves the limits both ways at once";
  }
  // Any posture projects to the amplitudes whose residual is orthogonal to the subspace.
  for (const auto& q : battery::postures(hand, 10, 11)) {
    const Amplitudes a = graspdb::dofs_to_eigengrasp(hand, q);
    const Dofs residual = q - hand.eigengrasp_origin() - basis * a;
    EXPECT_LT((basis.transpose() * residual).norm(), 1e-12 * (1.0 + q.norm())) << q.transpose();
  }
}

TYPED_TEST_P(HandBattery, PosturesRespectTheLimits) {
  namespace battery = graspdb::hand_battery;
  using Hand = graspdb::Hand<TypeParam>;
  using Dofs = typename Hand::Dofs;
  const auto& hand = this->hand_;
  const auto within = [&](const Dofs& q) {
    return (q.array() >= hand.lower().array()).all() && (q.array() <= hand.upper().array()).all();
  };
  const auto joints_within = [&](const typename Hand::JointValues& v) {
    for (int j = 0; j < Hand::joint_count; ++j) {
      const double slack = 1e-12 * (1.0 + std::abs(v[j]));
      const graspdb::JointSpec& joint = hand.joint(j);
      if (!(v[j] >= joint.lower - slack && v[j] <= joint.upper + slack)) return false;
    }
    return true;
  };
  EXPECT_TRUE(within(hand.eigengrasp_origin()));
  for (const Dofs& q : battery::postures(hand, 40, 13)) {
    EXPECT_TRUE(joints_within(hand.joint_values(q))) << q.transpose();
  }
  EXPECT_EQ(hand.clamp(hand.lower() - Dofs::Ones()), hand.lower());
  EXPECT_EQ(hand.clamp(hand.upper() + Dofs::Ones()), hand.upper());
  for (int e = 0; e < Hand::eigengrasp_dim; ++e) {
    for (const double t : {-100.0, 100.0}) {
      const Dofs q = graspdb::eigengrasp_to_dofs(hand, t * Hand::Amplitudes::Unit(e));
      EXPECT_TRUE(within(q)) << "eigengrasp " << e << " amplitude " << t;
    }
  }
  // Closing on nothing drives every moving DOF to a limit or a self-contact, never past.
  const graspdb::Object far = battery::sphere(0.01 * battery::hand_reach(hand));
  auto start = graspdb::HandState<TypeParam>::at(hand, graspdb::Pose::Identity(),
                                                 battery::open_posture(hand));
  start.pose.translation() = graspdb::Vec3(100.0 * battery::hand_reach(hand), 0.0, 0.0);
  const auto closed = graspdb::autograsp(hand, start, far, this->scratch_);
  EXPECT_TRUE(within(closed.state.dofs)) << closed.state.dofs.transpose();
  EXPECT_TRUE(joints_within(closed.state.joints)) << closed.state.joints.transpose();
}

TYPED_TEST_P(HandBattery, AutograspAgreesWithTheFixedStepClosure) {
  namespace battery = graspdb::hand_battery;
  const auto& hand = this->hand_;
  auto& scratch = this->scratch_;
  const double bound = battery::two_fixed_steps(hand);
  const double reach = battery::hand_reach(hand);
  int closed_on_sphere = 0;
  for (const auto& start : battery::sphere_starts(hand)) {
    // The middle sphere, from each posture with the approach axis through its centre.
    if (start.sphere != 1 || !start.centred) continue;
    const graspdb::Object ball = battery::sphere(start.radius);
    const auto approached =
        graspdb::approach_until_contact(hand, start.state, ball, 3.0 * reach, scratch);
    ASSERT_FALSE(approached.started_in_collision);
    const auto fast = graspdb::autograsp(hand, approached.state, ball, scratch);
    const auto fast_state = fast.state;
    const auto stepped = graspdb::autograsp_stepped(hand, approached.state, ball, scratch);
    // The postures (joint values) within two of GraspIt!'s steps: the stepped closure notices
    // a contact only at the end of a step, so links that touch within one step of each other
    // may stop in either order. (A breakaway DOF runs on past its held joints, so the DOFs
    // themselves may differ by more.)
    EXPECT_LE((fast_state.joints - stepped.state.joints).cwiseAbs().maxCoeff(), bound)
        << "fast " << fast_state.joints.transpose() << "\nstepped "
        << stepped.state.joints.transpose();
    EXPECT_FALSE(graspdb::in_collision(hand, fast_state, ball, scratch));
    closed_on_sphere += stepped.contacts.empty() ? 0 : 1;
  }
  EXPECT_GT(closed_on_sphere, 0) << "no start closed the hand on the sphere";
}

TYPED_TEST_P(HandBattery, ContactsLieOnTheSurfaceWithInwardNormals) {
  namespace battery = graspdb::hand_battery;
  const auto& hand = this->hand_;
  const graspdb::DevelopOptions options = battery::develop_options(hand);
  std::size_t checked = 0;
  for (const auto& start : battery::sphere_starts(hand)) {
    const graspdb::Object ball = battery::sphere(start.radius);
    const auto grasp = graspdb::develop_grasp(hand, start.state, ball, this->scratch_, options);
    for (const graspdb::Contact& c : grasp.contacts) {
      ASSERT_GE(c.link, 0);
      ASSERT_LT(c.link, graspdb::Hand<TypeParam>::link_count);
      const auto surface = graspdb::closest_point(ball.tree(), c.point);
      ASSERT_TRUE(surface.has_value());
      EXPECT_LT(surface->distance, 1e-6 * start.radius) << "contact on " << hand.link(c.link).name;
      EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
      EXPECT_GT(c.normal.dot(-c.point.normalized()), 0.99)
          << "contact on " << hand.link(c.link).name;
      EXPECT_EQ(c.mu, hand.link(c.link).mu);
      ++checked;
    }
    if (grasp.quality.form_closure || checked >= 20) break;
  }
  EXPECT_GT(checked, 0u) << "no start touched a sphere";
}

TYPED_TEST_P(HandBattery, FindsAFormClosureGraspOfASphere) {
  namespace battery = graspdb::hand_battery;
  const auto& hand = this->hand_;
  const graspdb::DevelopOptions options = battery::develop_options(hand);
  for (const auto& start : battery::sphere_starts(hand)) {
    const graspdb::Object ball = battery::sphere(start.radius);
    const auto grasp = graspdb::develop_grasp(hand, start.state, ball, this->scratch_, options);
    if (grasp.status != graspdb::DevelopStatus::ok || !grasp.quality.form_closure) continue;
    EXPECT_GT(grasp.quality.epsilon, 0.0);
    EXPECT_FALSE(graspdb::in_collision(hand, grasp.closed, ball, this->scratch_)) << grasp.closed;
    return;
  }
  ADD_FAILURE() << "no start developed into a form-closure grasp of a sphere";
}

TYPED_TEST_P(HandBattery, JointsHaveUniqueNames) {
  const auto& hand = this->hand_;
  std::set<std::string_view> names;
  for (int j = 0; j < graspdb::Hand<TypeParam>::joint_count; ++j) {
    const std::string_view name = hand.joint(j).name;
    EXPECT_FALSE(name.empty()) << "joint " << j << " has no name";
    EXPECT_TRUE(names.insert(name).second || name.empty())
        << "joint " << j << " repeats the name " << name;
  }
}

REGISTER_TYPED_TEST_SUITE_P(HandBattery, OpenPosturesAreFreeOfSelfCollision,
                            ChainsAreContiguousInAnyPosture, EigengraspsRoundTripInsideTheLimits,
                            PosturesRespectTheLimits, AutograspAgreesWithTheFixedStepClosure,
                            ContactsLieOnTheSurfaceWithInwardNormals,
                            FindsAFormClosureGraspOfASphere, JointsHaveUniqueNames);

/// Instantiates the hand battery as `name` for the hand policies that follow (see the file
/// comment). Use it once per name, in any namespace.
#define GRASPDB_HAND_BATTERY(name, ...)                                             \
  using name##_graspdb_hand_battery_hands = ::testing::Types<__VA_ARGS__>;          \
  INSTANTIATE_TYPED_TEST_SUITE_P(name, HandBattery, name##_graspdb_hand_battery_hands, \
                                 ::graspdb::hand_battery::HandNames)
