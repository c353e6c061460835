#pragma once
/// \file
/// `Hand<H>`: the model every hand algorithm runs on, built once from a hand policy's tables
/// (concepts.hpp). It checks the tables, precomputes the constant parts of each joint's
/// transform (its origin, its DH tail; a fixed joint's whole transform), flattens
/// the link geometry into one array of convex shapes, and derives what the motion queries
/// need: which joints move which links, how far a link can move per radian of each joint,
/// and which link pairs may collide. Immutable after construction, so one `Hand` serves any
/// number of threads.
///
/// Frames: link poses are in the palm frame (the hand's base); a `HandState` places the
/// approach frame in the object frame, and `palm_pose(state)` the palm.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/LU>

#include "graspdb/core/error.hpp"
#include "graspdb/hand/concepts.hpp"
#include "graspdb/hand/eigengrasp_reach.hpp"
#include "graspdb/hand/spec.hpp"

namespace graspdb {

template <HandModel H>
class Hand {
 public:
  using Policy = H;
  static constexpr int dof = H::dof;
  static constexpr int eigengrasp_dim = H::eigengrasp_dim;
  static constexpr int joint_count = H::joint_count;
  static constexpr int link_count = H::link_count;
  static constexpr int chain_count = H::chain_count;

  /// DOF values (rad, or m for prismatic DOFs).
  using Dofs = Eigen::Matrix<double, dof, 1>;
  /// Eigengrasp amplitudes.
  using Amplitudes = Eigen::Matrix<double, eigengrasp_dim, 1>;
  /// Joint values `ratio * q` (before the offset; 0 for fixed joints).
  using JointValues = Eigen::Matrix<double, joint_count, 1>;
  using EigengraspBasis = Eigen::Matrix<double, dof, eigengrasp_dim>;
  /// Pose of every link in the palm frame, palm first.
  using LinkPoses = std::array<Pose, link_count>;

  /// Throws `Error` naming the hand and the table entry when the policy's tables are
  /// inconsistent (sizes, indices, limits, empty geometry, non-finite values).
  Hand() : links_(H::links()), approach_frame_(H::approach_frame()) {
    validate();
    precompute();
  }

  static constexpr std::string_view name() noexcept { return H::name; }

  // --- DOFs and joints --------------------------------------------------------------------

  const DofSpec& dof_spec(int d) const noexcept { return H::dofs[static_cast<std::size_t>(d)]; }
  const JointSpec& joint(int j) const noexcept { return H::joints[static_cast<std::size_t>(j)]; }
  const Dofs& lower() const noexcept { return lower_; }
  const Dofs& upper() const noexcept { return upper_; }
  /// Autograsp's velocity factor per DOF (DofSpec::velocity).
  const Dofs& velocity() const noexcept { return velocity_; }

  /// `q` clamped into the DOF limits.
  Dofs clamp(const Dofs& q) const noexcept { return q.cwiseMax(lower_).cwiseMin(upper_); }

  /// Whether joint j follows a DOF (is not a fixed joint).
  bool follows_dof(int j) const noexcept { return joint(j).kind != JointKind::fixed; }

  /// Joint values that follow the DOFs: `ratio * q` for every joint, 0 for fixed joints.
  JointValues joint_values(const Dofs& q) const noexcept {
    JointValues v;
    for (int j = 0; j < joint_count; ++j) v[j] = follows_dof(j) ? joint(j).ratio * q[joint(j).dof] : 0.0;
    return v;
  }

  /// Joint j's frame (its `origin`) in the frame before it; its axis runs through this
  /// frame's origin. The identity for a DH row, and for a fixed joint (whose origin is part of
  /// its constant transform).
  const Pose& joint_origin(int j) const noexcept { return joint_origin_[static_cast<std::size_t>(j)]; }
  /// Joint j's unit axis in its joint frame (`joint_origin`): z for a DH row.
  const Vec3& joint_axis(int j) const noexcept { return axis_[static_cast<std::size_t>(j)]; }

  /// The base of chain `c` in the palm frame.
  const Pose& chain_base(int c) const noexcept { return chain_base_[static_cast<std::size_t>(c)]; }

  /// The joints of chain `c`: indices [first, last).
  std::pair<int, int> chain_joints(int c) const noexcept {
    return chain_joints_[static_cast<std::size_t>(c)];
  }

  // --- links and geometry -----------------------------------------------------------------

  std::span<const LinkSpec> links() const noexcept { return links_; }
  const LinkSpec& link(int k) const noexcept { return links_[static_cast<std::size_t>(k)]; }
  /// Every link's shapes, link after link, each placed in its link's frame.
  std::span<const PlacedShape> shapes() const noexcept { return shapes_; }
  /// The shapes of link k: indices [first, last) into `shapes()`.
  std::pair<int, int> link_shapes(int k) const noexcept {
    return link_shapes_[static_cast<std::size_t>(k)];
  }
  /// The link each shape belongs to.
  int shape_link(int s) const noexcept { return shape_link_[static_cast<std::size_t>(s)]; }
  /// Radius of a ball about link k's frame origin containing its shapes (m).
  double link_radius(int k) const noexcept { return link_radius_[static_cast<std::size_t>(k)]; }
  /// Whether joint j moves link k (j is a moving joint in k's chain, at or before k's joint).
  bool moves(int j, int k) const noexcept {
    const int kj = link(k).joint;
    return kj >= 0 && follows_dof(j) && joint(j).chain == link(k).chain && j <= kj;
  }
  /// An upper bound on how far any point of link k moves per unit change of joint j's value
  /// (m/rad for revolute joints: a bound on the distance from j's axis to k's points over all
  /// postures; 1 for prismatic joints); 0 when j does not move k.
  double reach(int j, int k) const noexcept {
    return reach_[static_cast<std::size_t>(j) * link_count + static_cast<std::size_t>(k)];
  }
  /// Link pairs tested for self-collision (LinkSpec::collides_with_palm, different chains).
  std::span<const std::pair<int, int>> collision_pairs() const noexcept { return pairs_; }
  /// The link carried last by each chain (the fingertip).
  int chain_tip(int c) const noexcept { return chain_tip_[static_cast<std::size_t>(c)]; }
  /// The fingertip point of chain c in its tip link's frame: the policy's `fingertips()`
  /// when it has one, else the tip link's frame origin.
  Vec3 fingertip(int c) const noexcept {
    if constexpr (requires { H::fingertips(); }) {
      return H::fingertips()[static_cast<std::size_t>(c)];
    } else {
      return Vec3::Zero();
    }
  }

  // --- eigengrasps and approach -----------------------------------------------------------

  const EigengraspBasis& eigengrasp_basis() const noexcept { return basis_; }
  /// The eigengrasp origin clamped into the DOF limits (GraspIt!'s `checkOrigin`).
  const Dofs& eigengrasp_origin() const noexcept { return origin_; }
  /// The amplitudes the planner searches eigengrasp `e` over: the policy's own
  /// (`eigengrasp_amplitude_ranges()`), else its reach from the origin over the DOF limits
  /// (`eigengrasp_reach`), in which case the full range moves its DOFs across their ranges.
  const AmplitudeRange& amplitude_range(int e) const noexcept {
    return amplitude_ranges_[static_cast<std::size_t>(e)];
  }
  /// The approach frame in the palm frame; its z axis is the approach direction.
  const Pose& approach_frame() const noexcept { return approach_frame_; }
  const Vec3 approach_direction() const noexcept { return approach_frame_.linear().col(2); }

  // --- kinematics -------------------------------------------------------------------------

  /// Link poses in the palm frame for joint values `v`.
  void forward_kinematics(const JointValues& v, LinkPoses& out) const noexcept {
    out[0] = Pose::Identity();
    for (int c = 0; c < chain_count; ++c) {
      Pose t = chain_base_[static_cast<std::size_t>(c)];
      const auto [first, last] = chain_joints(c);
      for (int j = first; j < last; ++j) {
        t = t * joint_transform(j, v[j]);
        const int k = joint_link_[static_cast<std::size_t>(j)];
        if (k >= 0) out[static_cast<std::size_t>(k)] = t;
      }
    }
  }

  /// The transform of joint j at joint value `value` (spec.hpp: O * M(value) * DH tail).
  Pose joint_transform(int j, double value) const noexcept {
    const JointSpec& s = joint(j);
    const std::size_t i = static_cast<std::size_t>(j);
    Pose motion = Pose::Identity();
    if (dh_revolute_[i]) {
      // The common case first, as the DH rows always computed it.
      motion.linear() = Eigen::AngleAxisd(value + s.offset, Vec3::UnitZ()).toRotationMatrix();
      return motion * tail_[i];
    }
    if (s.kind == JointKind::fixed) return tail_[i];
    const double angle = s.kind == JointKind::revolute ? value + s.offset : s.offset;
    motion.linear() = Eigen::AngleAxisd(angle, axis_[i]).toRotationMatrix();
    if (s.kind == JointKind::prismatic) motion.translation() = value * axis_[i];
    if (!has_origin_[i]) return motion * tail_[i];
    return joint_origin_[i] * (motion * tail_[i]);
  }

 private:
  [[noreturn]] static void fail(const std::string& where, const std::string& why) {
    throw Error(std::string("hand '") + std::string(H::name) + "'", where, why);
  }

  void validate() const {
    for (int d = 0; d < dof; ++d) {
      const DofSpec& s = dof_spec(d);
      if (!(std::isfinite(s.lower) && std::isfinite(s.upper) && s.lower <= s.upper &&
            std::isfinite(s.velocity))) {
        fail("dof " + std::to_string(d), "limits must be finite with lower <= upper");
      }
    }
    int previous_chain = 0;
    for (int j = 0; j < joint_count; ++j) {
      const JointSpec& s = joint(j);
      const std::string where = "joint " + std::to_string(j);
      if (s.chain < 0 || s.chain >= chain_count) fail(where, "chain index out of range");
      if (s.chain < previous_chain) fail(where, "joints must be listed chain by chain");
      previous_chain = s.chain;
      const bool fixed = s.kind == JointKind::fixed;
      if (fixed && s.dof != -1) fail(where, "is fixed, so follows no DOF: dof must be -1");
      if (!fixed && (s.dof < 0 || s.dof >= dof)) fail(where, "dof index out of range");
      if (!(std::isfinite(s.ratio) && (fixed || s.ratio != 0.0) && std::isfinite(s.offset) &&
            std::isfinite(s.d) && std::isfinite(s.a) && std::isfinite(s.alpha) &&
            std::isfinite(s.lower) && std::isfinite(s.upper) && s.lower <= s.upper)) {
        fail(where, "needs a non-zero finite ratio, finite DH values and lower <= upper");
      }
      if (fixed && !(s.lower <= 0.0 && 0.0 <= s.upper)) fail(where, "is fixed at 0, outside its limits");
      const Vec3 axis = to_vec3(s.axis);
      if (!(to_vec3(s.origin.xyz).allFinite() && to_vec3(s.origin.rpy).allFinite() &&
            axis.allFinite())) {
        fail(where, "origin and axis must be finite");
      }
      if (!(axis.norm() > 1e-12)) fail(where, "axis has zero length");
    }
    if (links_.size() != static_cast<std::size_t>(link_count)) {
      fail("links()", "has " + std::to_string(links_.size()) + " links, link_count is " +
                          std::to_string(link_count));
    }
    if (links_[0].joint != -1) fail("link 0", "must be the palm (joint -1)");
    for (int c = 0; c < chain_count; ++c) {
      const ChainSpec& s = H::chains[static_cast<std::size_t>(c)];
      if (!(to_vec3(s.translation).allFinite() && to_vec3(s.rpy).allFinite() &&
            to_vec3(s.axis_angle.axis).allFinite() && std::isfinite(s.axis_angle.angle) &&
            (s.axis_angle.angle == 0.0 || to_vec3(s.axis_angle.axis).norm() > 1e-12))) {
        fail("chain " + std::to_string(c), "base must be finite, with a non-zero axis when turned");
      }
    }
    for (int k = 0; k < link_count; ++k) {
      const LinkSpec& l = link(k);
      const std::string where = "link " + std::to_string(k) + " '" + std::string(l.name) + "'";
      if (l.shapes.empty()) fail(where, "has no shapes");
      if (!(std::isfinite(l.mu) && l.mu >= 0.0)) fail(where, "mu must be finite and >= 0");
      if (l.contact == LinkContact::soft && !HasSoftContactModel<H>) {
        fail(where, "has soft contacts, but the hand names no soft_contact_model");
      }
      if (k > 0) {
        if (l.joint < 0 || l.joint >= joint_count) fail(where, "joint index out of range");
        if (joint(l.joint).chain != l.chain) fail(where, "chain differs from its joint's");
        for (int m = 1; m < k; ++m) {
          if (link(m).joint == l.joint) fail(where, "shares its joint with another link");
        }
      }
    }
    const EigengraspBasis basis = H::eigengrasp_basis();
    const Dofs origin = H::eigengrasp_origin();
    if (!basis.allFinite() || !origin.allFinite()) fail("eigengrasps", "not finite");
    for (int e = 0; e < eigengrasp_dim; ++e) {
      if (!(basis.col(e).norm() > 1e-12)) fail("eigengrasp " + std::to_string(e), "is zero");
    }
    Eigen::FullPivLU<EigengraspBasis> lu(basis);
    if (lu.rank() != eigengrasp_dim) fail("eigengrasps", "are linearly dependent");
    if (!approach_frame_.matrix().allFinite()) fail("approach_frame()", "not finite");
  }

  /// A bound (m) on the distance from joint m's frame origin to joint m+1's over all joint
  /// values: m's DH tail and sliding, then m+1's origin offset.
  double frame_step(int m) const noexcept {
    const JointSpec& s = joint(m);
    const double next = (joint_origin_[static_cast<std::size_t>(m) + 1].translation()).norm();
    if (s.kind == JointKind::fixed) return tail_[static_cast<std::size_t>(m)].translation().norm() + next;
    if (s.kind == JointKind::revolute) return std::hypot(s.a, s.d) + next;
    const double stroke = std::max(std::abs(s.lower), std::abs(s.upper));
    if (axis_[static_cast<std::size_t>(m)] == Vec3::UnitZ()) {
      // Sliding along z, as a DH row's d.
      return std::hypot(s.a, std::max(std::abs(s.d + s.lower), std::abs(s.d + s.upper))) + next;
    }
    return std::hypot(s.a, s.d) + stroke + next;
  }

  void precompute() {
    for (int d = 0; d < dof; ++d) {
      lower_[d] = dof_spec(d).lower;
      upper_[d] = dof_spec(d).upper;
      velocity_[d] = dof_spec(d).velocity;
    }
    // A DOF's limits are also those its joints' limits allow (GraspIt!'s DOF::updateMinMax).
    for (int j = 0; j < joint_count; ++j) {
      const JointSpec& s = joint(j);
      if (!follows_dof(j)) continue;
      const double a = s.lower / s.ratio, b = s.upper / s.ratio;
      lower_[s.dof] = std::max(lower_[s.dof], std::min(a, b));
      upper_[s.dof] = std::min(upper_[s.dof], std::max(a, b));
    }
    for (int d = 0; d < dof; ++d) {
      if (lower_[d] > upper_[d]) fail("dof " + std::to_string(d), "its joints' limits exclude each other");
    }
    basis_ = H::eigengrasp_basis();
    for (int e = 0; e < eigengrasp_dim; ++e) basis_.col(e).normalize();
    origin_ = clamp(H::eigengrasp_origin());
    for (int e = 0; e < eigengrasp_dim; ++e) {
      AmplitudeRange& r = amplitude_ranges_[static_cast<std::size_t>(e)];
      const std::string where = "eigengrasp " + std::to_string(e);
      if constexpr (HasEigengraspAmplitudeRanges<H>) {
        r = H::eigengrasp_amplitude_ranges()[static_cast<std::size_t>(e)];
        if (!(std::isfinite(r.lower) && std::isfinite(r.upper) && r.lower <= 0.0 && 0.0 <= r.upper &&
              r.lower < r.upper)) {
          fail(where, "amplitude range must be finite with lower <= 0 <= upper, lower < upper");
        }
      } else {
        r = eigengrasp_reach(origin_, basis_.col(e), lower_, upper_);
        if (!(r.lower < r.upper)) fail(where, "moves no DOF whose limits leave it a range");
      }
    }

    for (int c = 0; c < chain_count; ++c) {
      chain_base_[static_cast<std::size_t>(c)] = chain_base_pose(H::chains[static_cast<std::size_t>(c)]);
      chain_joints_[static_cast<std::size_t>(c)] = {joint_count, joint_count};
    }
    for (int j = joint_count; j-- > 0;) chain_joints_[static_cast<std::size_t>(joint(j).chain)].first = j;
    for (int j = 0; j < joint_count; ++j) {
      auto& range = chain_joints_[static_cast<std::size_t>(joint(j).chain)];
      range.second = j + 1;
      const JointSpec& s = joint(j);
      const std::size_t i = static_cast<std::size_t>(j);
      Pose f = Pose::Identity();
      f.translation() = Vec3(s.a, 0.0, s.d);
      f.linear() = Eigen::AngleAxisd(s.alpha, Vec3::UnitX()).toRotationMatrix();
      axis_[i] = to_vec3(s.axis).normalized();
      joint_origin_[i] = origin_pose(s.origin);
      has_origin_[i] = s.origin.xyz != std::array<double, 3>{0.0, 0.0, 0.0} ||
                       s.origin.rpy != std::array<double, 3>{0.0, 0.0, 0.0};
      if (s.kind == JointKind::fixed) {
        // Constant: fold the origin and the offset turn into one transform.
        Pose turn = Pose::Identity();
        turn.linear() = Eigen::AngleAxisd(s.offset, axis_[i]).toRotationMatrix();
        f = joint_origin_[i] * turn * f;
        joint_origin_[i] = Pose::Identity();
        has_origin_[i] = false;
      }
      tail_[i] = f;
      dh_revolute_[i] = s.kind == JointKind::revolute && !has_origin_[i] && axis_[i] == Vec3::UnitZ();
      joint_link_[i] = -1;
    }
    for (auto& range : chain_joints_) {
      if (range.first == joint_count) range.second = joint_count;
    }
    chain_tip_.fill(0);
    for (int k = 0; k < link_count; ++k) {
      const LinkSpec& l = link(k);
      if (k > 0) {
        joint_link_[static_cast<std::size_t>(l.joint)] = k;
        const int tip = chain_tip_[static_cast<std::size_t>(l.chain)];
        if (tip == 0 || link(tip).joint < l.joint) chain_tip_[static_cast<std::size_t>(l.chain)] = k;
      }
      const int first = static_cast<int>(shapes_.size());
      double radius = 0.0;
      for (const PlacedShape& p : l.shapes) {
        shapes_.push_back(p);
        shape_link_.push_back(k);
        const double r = std::visit([](const auto& s) { return s.bounding_radius(); }, p.shape);
        radius = std::max(radius, p.offset.translation().norm() + r);
      }
      link_shapes_[static_cast<std::size_t>(k)] = {first, static_cast<int>(shapes_.size())};
      link_radius_[static_cast<std::size_t>(k)] = radius;
    }
    // Reach: the points of link k are rigid in joint kj's frame (after its origin), up to the
    // motion about that joint's axis, so their distance from the frame's origin (on the axis)
    // is bounded per shape; from an earlier joint j's origin add the distances between the
    // joint frames' origins in between (a fixed joint's frame is the one before it).
    reach_.assign(static_cast<std::size_t>(joint_count) * link_count, 0.0);
    for (int k = 1; k < link_count; ++k) {
      const int kj = link(k).joint;
      double own = 0.0;
      const auto [first, last] = link_shapes_[static_cast<std::size_t>(k)];
      for (int sh = first; sh < last; ++sh) {
        const PlacedShape& p = shapes_[static_cast<std::size_t>(sh)];
        const double r = std::visit([](const auto& shape) { return shape.bounding_radius(); }, p.shape);
        own = std::max(own, (tail_[static_cast<std::size_t>(kj)] * p.offset.translation()).norm() + r);
      }
      if (joint(kj).kind == JointKind::prismatic) {
        own = link_radius(k) + std::max(std::abs(joint(kj).lower), std::abs(joint(kj).upper)) +
              std::hypot(joint(kj).a, joint(kj).d);
      }
      for (int j = 0; j < joint_count; ++j) {
        if (!moves(j, k)) continue;
        if (joint(j).kind == JointKind::prismatic) {
          reach_[static_cast<std::size_t>(j) * link_count + k] = 1.0;
          continue;
        }
        double r = own;
        for (int m = j; m < kj; ++m) r += frame_step(m);
        reach_[static_cast<std::size_t>(j) * link_count + k] = r;
      }
    }
    for (int k = 1; k < link_count; ++k) {
      if (link(k).collides_with_palm) pairs_.emplace_back(0, k);
      for (int m = k + 1; m < link_count; ++m) {
        if (link(k).chain != link(m).chain) pairs_.emplace_back(k, m);
      }
    }
  }

  std::vector<LinkSpec> links_;
  Pose approach_frame_;
  Dofs lower_, upper_, velocity_;
  EigengraspBasis basis_;
  Dofs origin_;
  std::array<AmplitudeRange, eigengrasp_dim> amplitude_ranges_;
  std::array<Pose, chain_count> chain_base_;
  std::array<std::pair<int, int>, chain_count> chain_joints_;
  /// Per joint: the DH tail `Tz(d) Tx(a) Rx(alpha)` (a fixed joint's whole transform), the
  /// origin, whether it is not the identity, the unit axis, and whether the joint is a plain
  /// DH revolute row (turning about z, no origin: forward kinematics' fast path).
  std::array<Pose, joint_count> tail_;
  std::array<Pose, joint_count> joint_origin_;
  std::array<bool, joint_count> has_origin_;
  std::array<Vec3, joint_count> axis_;
  std::array<bool, joint_count> dh_revolute_;
  std::array<int, joint_count> joint_link_;
  std::array<int, chain_count> chain_tip_;
  std::vector<PlacedShape> shapes_;
  std::vector<int> shape_link_;
  std::array<std::pair<int, int>, link_count> link_shapes_;
  std::array<double, link_count> link_radius_;
  std::vector<double> reach_;
  std::vector<std::pair<int, int>> pairs_;
};

}  // namespace graspdb
