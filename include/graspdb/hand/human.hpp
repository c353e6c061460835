#pragma once
/// \file
/// The 20-DOF human hand (GraspIt!'s `HumanHand20DOF.xml`, the CGDB's "Human"), in metres.
/// Five chains: index, middle, ring and pinky, each an abduction joint and three flexion
/// joints (MCP, PIP, DIP); the thumb, two joints at its base (CMC), then MCP and IP. Every DOF
/// drives one joint with ratio 1 and is rigid, so DOF limits are joint limits. Autograsp
/// closes the flexion DOFs; the abductions (d0, d4, d8, d12) and the thumb base (d16, d17)
/// have velocity 0 and keep the pre-grasp's values.
///
/// Frames (those of `HumanHand20DOF.xml`). In the palm frame the fingers extend toward -x, the palm
/// faces -y (the approach direction), the index finger is at +z and the pinky at -z. A
/// finger's base `T(p) Rx(-90 deg)` and its abduction row (a = 0, alpha = 90 deg) leave the
/// finger at `Ry(abduction)` in palm axes, so flexion turns about the palm's z axis and a
/// positive flexion moves the finger toward -y, onto the palm. The flexion rows' `a` is
/// negative, so each phalanx's link frame sits at the *distal* end of its segment (as on the
/// Barrett) and the phalanx lies along the frame's +x axis, from x = 0 (the next joint) to
/// x = |a| (its own joint); +y is dorsal, -y palmar, z runs across the finger. The thumb's
/// rows have positive `a`: thumb1 (the metacarpal, after j17) and thumb2 (after j18) lie along
/// -x of their frames, from x = -a to 0; thumb3 (after j19, a = 0, alpha = 90 deg) starts at
/// the IP joint, its frame's origin, and lies along the frame's +z axis.
///
/// Geometry, an approximation (GraspIt!'s VRML bodies are not used): every phalanx is a
/// rounded box (`Box` grown by a margin) of its body's bounding-box size (length, thickness,
/// width), centred on the joint axis across, rounded by half its smaller cross dimension so
/// that its sides are round. A proximal or middle phalanx is centred on its DH segment and at
/// least 2 mm longer than it, a distal one starts 1 mm behind its DIP (IP) joint and runs its
/// bounding-box length toward the tip (`Human::fingertips()`). Each phalanx therefore contains
/// the centres of the joints at its ends: consecutive links touch whatever the posture, and
/// the proximal links contain their root joint, which lies inside the palm. Two widths are
/// narrowed so that straight, unspread fingers clear each other: ring1 from 25.2 to 23.4 mm
/// and pinky1 from 28.4 to 20.4 mm (the ring and pinky MCP joints are 22.4 mm apart, and the
/// pinky body's box, wider than the ring's, holds more than the phalanx).
///
/// The palm is one convex prism. Its palmar face is the plane y = -15 mm through GraspIt!'s
/// approach reference location (-130, -15, 0) mm, the approach frame's origin; its thickness
/// and width are the bounding box's 62.8 and 102.4 mm (y up to 47.8 mm, z from -54.3 to
/// 48.1 mm, spanning the index and pinky sides); x runs from 0.9 mm at the wrist to the
/// knuckle line, 16 mm beyond the four MCP joints, which reaches the box's -161.7 mm at the
/// middle and ring fingers. The real palm is cupped: GraspIt!'s palm contacts lie up to 8 mm
/// inside the flat face toward the fingers, so palm contacts there form a little early, never
/// late. The fingers close onto this face: fully flexed, the fingertips press into it.
///
/// Contacts: the distal phalanges are skin (soft-finger contacts, mu 1.0), every other link,
/// the palm included, is plastic (point contacts, mu 0.4). Only the links that can fold onto
/// the palm (middle and distal phalanges, thumb2 and thumb3) are tested against it.
///
/// Eigengrasps: `Human` uses the two Santello eigengrasps of `human_eigen.xml`. The paper
/// plans pre-grasps in the 2-D eigengrasp subspace of Ciocarlie et al., and GraspIt!'s manual
/// says the 20-DOF model carries "only the 2 dominant (Santello) eigengrasps". `HumanCgdb` is
/// the same hand with the first two eigengrasps and the origin of `human_eigen_cgdb.xml`, the
/// set `HumanHand20DOF.xml` loads.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string_view>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/contact/soft_finger.hpp"
#include "graspdb/hand/concepts.hpp"
#include "graspdb/hand/material.hpp"
#include "graspdb/hand/spec.hpp"

namespace graspdb {

namespace detail {

constexpr double human_deg = std::numbers::pi / 180.0;
constexpr double human_mm = 1e-3;

/// How far a distal phalanx reaches behind its DIP (IP) joint, and the least reach of the
/// other phalanges beyond each joint of their segment (mm).
constexpr double human_joint_overlap = 1.0;

/// A phalanx's bounding-box size (mm): length along the phalanx, thickness (palmar-dorsal),
/// width.
struct HumanPhalanx {
  double length, thickness, width;
};

/// A rounded box in a link frame (mm in, m out): from `lo` to `hi` along axis `axis` (0 = x,
/// 2 = z), thickness along y (along x when the phalanx lies along z), both cross dimensions
/// centred on the axis; rounded by half the smaller cross dimension.
inline PlacedShape human_rounded_box(int axis, double lo, double hi, double thickness,
                                     double width) {
  const double rounding = 0.5 * std::min(thickness, width);
  const double length = hi - lo;
  Vec3 half = axis == 0 ? Vec3(length, thickness, width) : Vec3(thickness, width, length);
  half = (0.5 * half - Vec3::Constant(rounding)).cwiseMax(0.0);
  Pose offset = Pose::Identity();
  offset.translation()[axis] = human_mm * 0.5 * (lo + hi);
  return {Box(human_mm * half, human_mm * rounding), offset};
}

/// A proximal or middle phalanx on a DH segment from x = `from` to x = `to` (mm).
inline PlacedShape human_segment(double from, double to, HumanPhalanx p) {
  const double centre = 0.5 * (from + to);
  const double half = 0.5 * std::max(p.length, std::abs(to - from) + 2.0 * human_joint_overlap);
  return human_rounded_box(0, centre - half, centre + half, p.thickness, p.width);
}

/// A finger's distal phalanx: from 1 mm behind the DIP joint at x = `dip` (mm) toward x < 0.
inline PlacedShape human_distal(double dip, HumanPhalanx p) {
  return human_rounded_box(0, dip + human_joint_overlap - p.length, dip + human_joint_overlap,
                           p.thickness, p.width);
}

/// The abduction row (limit +-`abduction` deg) and the three flexion rows ([-10, 90] deg) of
/// finger `chain`, DH `a` in mm.
constexpr std::array<JointSpec, 4> human_finger(int chain, double abduction, double a1,
                                                double a2, double a3) {
  const auto flexion = [chain](int dof, double a) {
    return JointSpec{chain, dof, 1.0, 0.0, 0.0, a * human_mm, 0.0, -10.0 * human_deg,
                     90.0 * human_deg};
  };
  const int d = 4 * chain;
  return {JointSpec{chain, d, 1.0, 0.0, 0.0, 0.0, 90.0 * human_deg, -abduction * human_deg,
                    abduction * human_deg},
          flexion(d + 1, a1), flexion(d + 2, a2), flexion(d + 3, a3)};
}

/// The joints' names: each joint follows the DOF of the same index, and is named after it.
inline constexpr std::array<std::string_view, 20> human_joint_names{
    "index_abduction_joint",  "index_mcp_joint",  "index_pip_joint",  "index_dip_joint",
    "middle_abduction_joint", "middle_mcp_joint", "middle_pip_joint", "middle_dip_joint",
    "ring_abduction_joint",   "ring_mcp_joint",   "ring_pip_joint",   "ring_dip_joint",
    "pinky_abduction_joint",  "pinky_mcp_joint",  "pinky_pip_joint",  "pinky_dip_joint",
    "thumb_cmc_0_joint",      "thumb_cmc_1_joint", "thumb_mcp_joint", "thumb_ip_joint"};

/// A rigid DOF with limits in degrees.
constexpr DofSpec human_dof(std::string_view name, double lower, double upper, double velocity) {
  return {name, lower * human_deg, upper * human_deg, velocity, DofKind::rigid};
}

/// A finger chain's base `T(p) Rx(-90 deg)`, p in mm.
constexpr ChainSpec human_finger_base(double x, double y, double z) {
  return {{x * human_mm, y * human_mm, z * human_mm},
          {1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0}};
}

/// The palm prism (see the file comment).
inline PlacedShape human_palm() {
  constexpr double y0 = -15.0, y1 = -15.0 + 62.8, z0 = -54.3, z1 = 48.1;
  // The outline in the x-z plane: the wrist edge, then the knuckle line 16 mm beyond the
  // index, middle, ring and pinky MCP joints.
  constexpr std::array<std::array<double, 2>, 6> outline{{{0.9, z0},
                                                          {0.9, z1},
                                                          {-140.06 - 16.0, z1},
                                                          {-145.66 - 16.0, 8.40},
                                                          {-145.66 - 16.0, -19.61},
                                                          {-134.46 - 16.0, z0}}};
  std::vector<Vec3> points;
  for (const auto& [x, z] : outline) {
    points.push_back(human_mm * Vec3(x, y0, z));
    points.push_back(human_mm * Vec3(x, y1, z));
  }
  return {ConvexPolytope(points), Pose::Identity()};
}

}  // namespace detail

/// The Santello eigengrasps of GraspIt!'s `human_eigen.xml` as columns, not normalised
/// (`Hand` normalises them; their norms are 3.24 and 3.22).
inline Eigen::Matrix<double, 20, 2> human_santello_eigengrasps() {
  Eigen::Matrix<double, 20, 2> e;
  e.col(0) << -1.0, 1.0, 0.3, 0.15, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.5, 0.15, 1.0, 1.0, 1.0, 0.3,
      -1.0, 1.0, 0.1, 0.1;
  e.col(1) << 0.0, -1.0, 1.0, 0.3, 0.0, -1.0, 1.0, 0.3, 0.0, -1.0, 1.0, 0.3, 0.0, -1.0, 1.0, 0.3,
      -1.0, 1.0, 0.0, 0.0;
  return e;
}

/// The origin of `human_eigen.xml` (rad).
inline Eigen::Matrix<double, 20, 1> human_santello_origin() {
  Eigen::Matrix<double, 20, 1> o;
  o << 0.1315, 0.7429, 0.8029, 0.4611, 0.0, 0.811, 0.7268, 0.4144, -0.1771, 0.7059, 0.611,
      0.4651, -0.1352, 0.5766, 0.1918, 0.2877, 0.0152, -0.7897, 0.7539, 0.3153;
  return o;
}

/// EG1 and EG2 of GraspIt!'s `human_eigen_cgdb.xml` (unit length in the file) as columns.
inline Eigen::Matrix<double, 20, 2> human_cgdb_eigengrasps() {
  Eigen::Matrix<double, 20, 2> e;
  e.col(0) << 0.034087, -0.32693, -0.17099, -0.10252, 4.88e-20, -0.41806, -0.19203, -0.13479,
      -0.0096439, -0.43483, -0.21957, -0.15292, -0.097505, -0.44251, -0.27362, -0.16543,
      -0.17303, -0.036373, -0.12276, -0.087935;
  e.col(1) << 0.074145, -0.28327, 0.26458, 0.28808, -1.89e-19, -0.37447, 0.34216, 0.31102,
      -0.085612, -0.26818, 0.19886, 0.26111, -0.066266, -0.099665, 0.18775, 0.21355, 0.20494,
      -0.12406, 0.25431, 0.054929;
  return e;
}

/// The origin of `human_eigen_cgdb.xml` (rad).
inline Eigen::Matrix<double, 20, 1> human_cgdb_origin() {
  Eigen::Matrix<double, 20, 1> o;
  o << 0.19197, 0.47323, 0.67992, 0.27881, 0.0, 0.49347, 0.82186, 0.25013, -0.2005, 0.5056,
      0.72864, 0.39479, -0.29755, 0.42906, 0.35904, 0.19415, 0.10917, -0.74088, 0.73897,
      0.046224;
  return o;
}

/// The 20-DOF human hand with the Santello eigengrasps (see the file comment).
struct Human {
  static constexpr std::string_view name = "human";
  /// The plastic links push as point contacts with friction, the skin fingertips as soft
  /// fingers (`LinkContact::soft`), both with GraspIt!'s 8 edges.
  using contact_model = PointWithFriction<8>;
  using soft_contact_model = SoftFinger<8>;
  static constexpr int dof = 20;
  static constexpr int eigengrasp_dim = 2;
  static constexpr int joint_count = 20;
  static constexpr int chain_count = 5;
  static constexpr int link_count = 16;

  /// Per finger: abduction, MCP, PIP, DIP; then the thumb's two base DOFs, MCP and IP.
  static constexpr std::array<DofSpec, dof> dofs{{
      detail::human_dof("index_abduction", -20.0, 20.0, 0.0),
      detail::human_dof("index_mcp", -10.0, 90.0, 1.0),
      detail::human_dof("index_pip", -10.0, 90.0, 1.0),
      detail::human_dof("index_dip", -10.0, 90.0, 1.0),
      detail::human_dof("middle_abduction", -10.0, 10.0, 0.0),
      detail::human_dof("middle_mcp", -10.0, 90.0, 1.0),
      detail::human_dof("middle_pip", -10.0, 90.0, 1.0),
      detail::human_dof("middle_dip", -10.0, 90.0, 1.0),
      detail::human_dof("ring_abduction", -20.0, 20.0, 0.0),
      detail::human_dof("ring_mcp", -10.0, 90.0, 1.0),
      detail::human_dof("ring_pip", -10.0, 90.0, 1.0),
      detail::human_dof("ring_dip", -10.0, 90.0, 1.0),
      detail::human_dof("pinky_abduction", -30.0, 30.0, 0.0),
      detail::human_dof("pinky_mcp", -10.0, 90.0, 1.0),
      detail::human_dof("pinky_pip", -10.0, 90.0, 1.0),
      detail::human_dof("pinky_dip", -10.0, 90.0, 1.0),
      detail::human_dof("thumb_cmc_0", -10.0, 70.0, 0.0),
      detail::human_dof("thumb_cmc_1", -50.0, 25.0, 0.0),
      detail::human_dof("thumb_mcp", 0.0, 90.0, 1.0),
      detail::human_dof("thumb_ip", 0.0, 100.0, 1.0),
  }};

  /// Chains 0-3 (index, middle, ring, pinky): joints 4c (abduction) to 4c + 3 (DIP), driven
  /// by DOFs 4c to 4c + 3. Chain 4 (thumb): joints 16-19, `theta = q + 0, 49.5, 5, 85 deg`.
  /// Each joint drives one DOF and is named after it (`index_mcp_joint`).
  static constexpr std::array<JointSpec, joint_count> joints = [] {
    using detail::human_deg, detail::human_mm;
    const std::array<std::array<JointSpec, 4>, 4> fingers{
        detail::human_finger(0, 20.0, -43.19, -29.56, -25.35),
        detail::human_finger(1, 10.0, -46.20, -30.99, -29.20),
        detail::human_finger(2, 20.0, -39.12, -28.31, -24.48),
        detail::human_finger(3, 30.0, -29.91, -21.10, -23.16)};
    std::array<JointSpec, joint_count> j{};
    for (std::size_t c = 0; c < 4; ++c) {
      for (std::size_t k = 0; k < 4; ++k) j[4 * c + k] = fingers[c][k];
    }
    j[16] = {4, 16, 1.0, 0.0, 0.0, 0.0, 90.0 * human_deg, -10.0 * human_deg, 70.0 * human_deg};
    j[17] = {4, 17, 1.0, 49.5 * human_deg, 0.0, 52.1193 * human_mm, 44.0 * human_deg,
             -50.0 * human_deg, 25.0 * human_deg};
    j[18] = {4, 18, 1.0, 5.0 * human_deg, 0.0, 40.7638 * human_mm, 0.0, 0.0, 90.0 * human_deg};
    j[19] = {4, 19, 1.0, 85.0 * human_deg, 0.0, 0.0, 90.0 * human_deg, 0.0, 100.0 * human_deg};
    for (std::size_t k = 0; k < j.size(); ++k) j[k].name = detail::human_joint_names[k];
    return j;
  }();

  /// The fingers at `T(p) Rx(-90 deg)`; the thumb at (-50.62, -11.51, 18.93) mm with
  /// GraspIt!'s `rotationMatrix` -0.1486 -0.9003 0.4089 0.2665 0.3618 0.8933 -0.9522 0.2418
  /// 0.1862 read column-major (the first three numbers are the first column) and replaced by
  /// its nearest rotation (polar decomposition; it moves no entry by more than 1e-4), so the
  /// chain's frames stay orthonormal.
  static constexpr std::array<ChainSpec, chain_count> chains{{
      detail::human_finger_base(-140.06, 11.20, 36.42),
      detail::human_finger_base(-145.66, 11.20, 8.40),
      detail::human_finger_base(-145.66, 5.60, -19.61),
      detail::human_finger_base(-134.46, -8.40, -42.02),
      {{-0.05062, -0.01151, 0.01893},
       {-0.14863310646100142, 0.26653391631505158, -0.95229610474763293, -0.90036253753140794,
        0.36178331499796518, 0.24178530558966344, 0.40896882604149271, 0.89334903841826852,
        0.18620417525769761}},
  }};

  /// Palm, then per chain its phalanges root to tip: the proximal phalanx on joint 1 (the
  /// abduction joint carries no link), middle on joint 2, distal on joint 3; thumb1 on j17,
  /// thumb2 on j18, thumb3 on j19.
  static std::vector<LinkSpec> links() {
    using detail::HumanPhalanx, detail::human_segment, detail::human_distal;
    const auto link = [](std::string_view name, int chain, int joint, PlacedShape shape) {
      const bool distal = name.back() == '3';
      const bool folds = name.back() != '1';
      return LinkSpec{name,
                      chain,
                      joint,
                      {std::move(shape)},
                      distal ? LinkContact::soft : LinkContact::point,
                      distal ? Skin::mu : Plastic::mu,
                      folds};
    };
    return {
        LinkSpec{"palm", -1, -1, {detail::human_palm()}, LinkContact::point, Plastic::mu, false},
        link("index1", 0, 1, human_segment(43.19, 0.0, HumanPhalanx{53.4, 34.8, 27.1})),
        link("index2", 0, 2, human_segment(29.56, 0.0, HumanPhalanx{30.5, 24.3, 24.3})),
        link("index3", 0, 3, human_distal(25.35, HumanPhalanx{30.3, 19.4, 22.7})),
        link("mid1", 1, 5, human_segment(46.20, 0.0, HumanPhalanx{57.8, 39.3, 27.8})),
        link("mid2", 1, 6, human_segment(30.99, 0.0, HumanPhalanx{31.5, 21.9, 23.8})),
        link("mid3", 1, 7, human_distal(29.20, HumanPhalanx{28.6, 17.4, 20.6})),
        link("ring1", 2, 9, human_segment(39.12, 0.0, HumanPhalanx{54.5, 39.5, 23.4})),
        link("ring2", 2, 10, human_segment(28.31, 0.0, HumanPhalanx{29.5, 23.8, 23.2})),
        link("ring3", 2, 11, human_distal(24.48, HumanPhalanx{29.5, 16.9, 19.6})),
        link("pinky1", 3, 13, human_segment(29.91, 0.0, HumanPhalanx{43.3, 33.8, 20.4})),
        link("pinky2", 3, 14, human_segment(21.10, 0.0, HumanPhalanx{26.6, 21.1, 19.5})),
        link("pinky3", 3, 15, human_distal(23.16, HumanPhalanx{29.8, 18.2, 19.0})),
        link("thumb1", 4, 17, human_segment(-52.1193, 0.0, HumanPhalanx{82.6, 47.2, 50.8})),
        link("thumb2", 4, 18, human_segment(-40.7638, 0.0, HumanPhalanx{42.9, 27.5, 29.8})),
        link("thumb3", 4, 19,
             detail::human_rounded_box(2, -detail::human_joint_overlap,
                                       34.2 - detail::human_joint_overlap, 22.3, 26.3)),
    };
  }

  /// The tip of each chain's distal phalanx on its axis, in that link's frame (m): index,
  /// middle, ring, pinky, thumb. A finger's is at x = |a3| + 1 mm - length (4 to 6 mm beyond
  /// the frame origin; 0.6 mm short of it on the middle finger, whose body is shorter than its
  /// DH segment), the thumb's at z = 33.2 mm.
  static std::array<Vec3, chain_count> fingertips() {
    using detail::human_mm, detail::human_joint_overlap;
    const auto finger = [](double dip, double length) {
      return Vec3(human_mm * (dip + human_joint_overlap - length), 0.0, 0.0);
    };
    return {finger(25.35, 30.3), finger(29.20, 28.6), finger(24.48, 29.5), finger(23.16, 29.8),
            Vec3(0.0, 0.0, human_mm * (34.2 - human_joint_overlap))};
  }

  /// The Santello eigengrasps (`human_santello_eigengrasps()`).
  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() {
    return human_santello_eigengrasps();
  }

  /// The Santello origin (`human_santello_origin()`).
  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() { return human_santello_origin(); }

  /// GraspIt!'s amplitude range, [-4, 4] for both (human_eigen.xml's `<Limits>`, and
  /// `PostureStateEigen`'s default for human_eigen_cgdb.xml, which gives none): the paper's
  /// searches, kept rather than the DOFs' reach.
  static std::array<AmplitudeRange, eigengrasp_dim> eigengrasp_amplitude_ranges() {
    return {{{-4.0, 4.0}, {-4.0, 4.0}}};
  }

  /// At GraspIt!'s reference location (-130, -15, 0) mm on the palmar face, approaching along
  /// -y: x = (1, 0, 0), y = (0, 0, 1), z = (0, -1, 0) in the palm frame.
  static Pose approach_frame() {
    Pose p = Pose::Identity();
    p.linear() << 1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0;
    p.translation() = Vec3(-0.130, -0.015, 0.0);
    return p;
  }
};

/// The same hand with the CGDB eigengrasps (`human_cgdb_eigengrasps()`, `human_cgdb_origin()`),
/// registered as "human-cgdb".
struct HumanCgdb : Human {
  static constexpr std::string_view name = "human-cgdb";

  /// EG1 and EG2 of `human_eigen_cgdb.xml`.
  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() {
    return human_cgdb_eigengrasps();
  }
  /// The origin of `human_eigen_cgdb.xml`.
  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() { return human_cgdb_origin(); }
};

static_assert(HandModel<Human> && HandModel<HumanCgdb>);

}  // namespace graspdb
