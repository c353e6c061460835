#pragma once
/// \file
/// The Barrett hand (BH8-262 as GraspIt!'s `Barrett.xml`, the model the CGDB used), in metres:
/// 4 DOFs (spread, and the closing of fingers F1, F2 and the thumb F3), two knuckle links
/// that spread symmetrically, and on every finger a proximal and a distal link coupled as
/// `theta_proximal = q + 5 deg`, `theta_distal = q / 3 + 40 deg`, with the breakaway clutch
/// letting the distal link close on after the proximal one is stopped. The material policy
/// sets the fingers' and palm's friction: `Barrett<Metal>` (mu 0.4), `Barrett<Rubber>` (1.0).
///
/// Geometry: every link is the real BH8-280's collision body, copied from the hand's URDF
/// (`examples/data/hands/barrett-bh8-280/bhand_model.urdf`, BSD 2-clause, (c) 2016 Barrett
/// Technology, `LICENSE` beside it): its 29 boxes exactly, and the 32-sided prisms of its OBJ
/// collision meshes (the palm's round body, the thumb's hinge, each knuckle's hinge) as the
/// cylinders they are inscribed in, at most 0.22 mm larger. Each body is placed in the
/// built-in link frame by the fixed map between the two files' frames
/// (`barrett_link_in_urdf`), under which the URDF's forward kinematics and GraspIt!'s DH rows
/// agree to a micrometre (tests/urdf/barrett_oracle.cpp). The URDF's proximal axes sit 3.6 mm
/// below its palm pad where GraspIt!'s sit 1 mm below the working surface (z = 0, the
/// approach direction +z), so the pad rises to z = 2.6 mm, the thumb's knuckle boss to
/// 4.75 mm and its hinge, about the thumb's proximal axis, to 14.6 mm. The knuckles overlap
/// the palm's bosses and the proximal links the knuckles, as in the URDF; only the distal
/// links, which can fold onto the palm, are tested against it.

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/hand/concepts.hpp"
#include "graspdb/hand/material.hpp"
#include "graspdb/hand/placement.hpp"
#include "graspdb/hand/spec.hpp"

namespace graspdb {

namespace detail {

constexpr double barrett_deg = std::numbers::pi / 180.0;
constexpr double barrett_mm = 1e-3;

/// A `<collision>` box of the BH8-280 URDF as the file writes it, in millimetres and radians:
/// its `size`, placed at `xyz` and turned by `rpy` (R = Rz(yaw) Ry(pitch) Rx(roll)) in its
/// URDF link's frame.
struct BarrettUrdfBox {
  std::array<double, 3> size;
  std::array<double, 3> xyz;
  std::array<double, 3> rpy;
};

/// A `<collision>` mesh of the URDF, a 32-sided prism, as the cylinder it is inscribed in
/// (mm): `radius` and `length`, its centre at `xyz` and its axis z turned by `rpy`. The radius
/// is the prism's rounded up by 1 um, as the OBJ writes its vertices to 1 um (some lie 0.4 um
/// past the round radius).
struct BarrettUrdfCylinder {
  double radius;
  double length;
  std::array<double, 3> xyz;
  std::array<double, 3> rpy;
};

/// `base_link`: `meshes/collision/base_link_cylinder.obj` (two prisms: the palm's round body
/// and the thumb's hinge about its proximal axis), then the wrist spine, the pad, F1 and F2's
/// knuckle boss and the thumb's.
constexpr std::array<BarrettUrdfCylinder, 2> barrett_urdf_palm_cylinders{{
    {45.001, 42.0, {0.0, 0.0, 21.0}, {0.0, 0.0, 0.0}},
    {16.001, 26.0, {0.0, -50.0, 75.0}, {0.0, std::numbers::pi / 2, 0.0}},
}};
constexpr std::array<BarrettUrdfBox, 4> barrett_urdf_palm_boxes{{
    {{26.0, 108.0, 26.0}, {0.0, -11.0, 54.0}, {0.0, 0.0, 0.0}},
    {{76.0, 46.0, 14.0}, {0.0, 0.0, 72.0}, {0.0, 0.0, 0.0}},
    {{26.0, 20.0, 10.0}, {0.0, 32.0, 68.0}, {-0.39, 0.0, 0.0}},
    {{26.0, 20.0, 10.0}, {0.0, -35.0, 70.0}, {-1.03, 0.0, 0.0}},
}};

/// `finger_<n>_prox_link` (F1 and F2's knuckle): `meshes/collision/prox_link_cylinder.obj`
/// (the hinge about the proximal axis), then the knuckle's arm and its chamfer.
constexpr std::array<BarrettUrdfCylinder, 1> barrett_urdf_knuckle_cylinders{{
    {16.001, 26.0, {-50.0, 0.0, 32.0}, {std::numbers::pi / 2, 0.0, 0.0}},
}};
constexpr std::array<BarrettUrdfBox, 2> barrett_urdf_knuckle_boxes{{
    {{70.0, 24.0, 26.0}, {-29.0, 0.0, 12.0}, {0.0, 0.0, 0.0}},
    {{20.0, 26.0, 10.0}, {-36.0, 0.0, 30.0}, {0.0, 1.029, 0.0}},
}};

/// `finger_<n>_med_link` (the proximal link, GraspIt!'s link2), every finger alike.
constexpr std::array<BarrettUrdfBox, 4> barrett_urdf_proximal_boxes{{
    {{36.0, 24.0, 18.0}, {-40.0, 3.0, 1.0}, {0.0, 0.0, 0.0}},
    {{32.0, 22.0, 10.0}, {-6.0, 1.0, 1.0}, {0.0, 0.0, 0.0}},
    {{20.0, 22.0, 10.0}, {-68.0, 3.0, 1.0}, {0.0, 0.0, 0.0}},
    {{8.0, 22.0, 18.0}, {-19.0, 1.0, 1.0}, {0.0, 0.0, 0.0}},
}};

/// `finger_<n>_dist_link` (GraspIt!'s link3): the pad, the root and the tip.
constexpr std::array<BarrettUrdfBox, 3> barrett_urdf_distal_boxes{{
    {{14.0, 38.0, 20.0}, {-22.0, 23.0, 0.0}, {0.0, 0.0, 0.8988}},
    {{18.0, 22.0, 20.0}, {-2.0, 2.0, 0.0}, {0.0, 0.0, 0.7766}},
    {{12.0, 12.0, 20.0}, {-38.0, 34.0, 0.0}, {0.0, 0.0, 1.614}},
}};

/// Per finger (F1, F2, thumb F3) the origin of the URDF's `finger_<n>_dist_joint` in its
/// medial link's frame (mm, z = 0): the distal axis, 70.000 mm from the proximal one.
constexpr std::array<std::array<double, 2>, 3> barrett_urdf_distal_axis{{
    {-69.936, 3.0},
    {-69.917, 3.4087},
    {-69.936, 3.0},
}};

/// The proximal joint angle theta (rad) of finger `chain` at which the URDF's medial joint
/// is 0: the URDF's distal axis lies this far above its medial frame's -x axis (2.456 deg
/// on F1 and the thumb, 2.791 deg on F2).
inline double barrett_urdf_medial_zero(int chain) noexcept {
  const auto& axis = barrett_urdf_distal_axis[static_cast<std::size_t>(chain)];
  return std::atan2(axis[1], -axis[0]);
}

/// The distal joint angle theta at which the URDF's distal joint is 0: both files' open
/// finger, GraspIt!'s distal link bent by `theta = q / 3 + 40 deg` at q = 0.
constexpr double barrett_urdf_distal_zero = 40.0 * barrett_deg;

/// A turn by `angle` (rad) about the unit `axis`.
inline Pose barrett_turn(const Vec3& axis, double angle) {
  return Pose(Eigen::AngleAxisd(angle, axis));
}

/// A translation given in mm.
inline Pose barrett_shift(double x, double y, double z) {
  Pose shift = Pose::Identity();
  shift.translation() = barrett_mm * Vec3(x, y, z);
  return shift;
}

/// A half turn about y, reversing z: the URDF's finger joints close by turning negatively
/// about their z axes, GraspIt!'s positively.
inline Pose barrett_flip() { return barrett_turn(Vec3::UnitY(), std::numbers::pi); }

}  // namespace detail

/// The frame of the built-in Barrett's link `link` (`Barrett<M>::links()` order) in the frame
/// of the corresponding link of the BH8-280 URDF, a fixed pose (m):
/// - palm in `base_link`: 76.4 mm up, the proximal axes' height in the URDF (41.5 + 33.9 mm)
///   over their height in GraspIt!'s palm frame (-1 mm);
/// - knuckle in `finger_<n>_prox_link`: the URDF's medial joint frame (origin xyz
///   (-50, 0, 33.9) mm, rpy (pi/2, 0, 0)) with z reversed;
/// - proximal link in `finger_<n>_med_link`: at the URDF's distal joint origin, turned about z
///   by minus `detail::barrett_urdf_medial_zero` (so x runs along the medial link), z reversed;
/// - distal link in `finger_<n>_dist_link`: that turn and reversal, then GraspIt!'s distal DH
///   row at `detail::barrett_urdf_distal_zero` (a turn of 40 deg about z, 55 mm along x).
/// Throws `Error` for a link outside [0, 9).
inline Pose barrett_link_in_urdf(int link) {
  using namespace detail;
  if (link < 0 || link >= 9) {
    throw Error("barrett_link_in_urdf", "link", std::to_string(link) + " is not in [0, 9)");
  }
  if (link == 0) return barrett_shift(0.0, 0.0, 76.4);
  if (link == 1 || link == 4) {
    return barrett_shift(-50.0, 0.0, 33.9) * barrett_turn(Vec3::UnitX(), std::numbers::pi / 2) *
           barrett_flip();
  }
  const int chain = link < 4 ? 0 : link < 7 ? 1 : 2;
  const Pose along_medial =
      barrett_turn(Vec3::UnitZ(), -barrett_urdf_medial_zero(chain)) * barrett_flip();
  const bool proximal = link == 2 || link == 5 || link == 7;
  if (proximal) {
    const auto& axis = barrett_urdf_distal_axis[static_cast<std::size_t>(chain)];
    return barrett_shift(axis[0], axis[1], 0.0) * along_medial;
  }
  return along_medial * barrett_turn(Vec3::UnitZ(), barrett_urdf_distal_zero) *
         barrett_shift(55.0, 0.0, 0.0);
}

namespace detail {

/// The URDF's `box` in the frame of a built-in link whose frame is `link_in_urdf`.
inline PlacedShape barrett_box(const BarrettUrdfBox& box, const Pose& link_in_urdf) {
  const Pose placed =
      barrett_shift(box.xyz[0], box.xyz[1], box.xyz[2]) * Pose(rpy_rotation(box.rpy));
  return {Box(0.5 * barrett_mm * to_vec3(box.size)),
          link_in_urdf.inverse(Eigen::Isometry) * placed};
}

/// The URDF's cylinder `c` in the frame of a built-in link whose frame is `link_in_urdf`.
inline PlacedShape barrett_cylinder(const BarrettUrdfCylinder& c, const Pose& link_in_urdf) {
  const Pose placed = barrett_shift(c.xyz[0], c.xyz[1], c.xyz[2]) * Pose(rpy_rotation(c.rpy));
  return {Cylinder(barrett_mm * c.radius, 0.5 * barrett_mm * c.length),
          link_in_urdf.inverse(Eigen::Isometry) * placed};
}

/// The shapes of built-in link `link`: its URDF cylinders, then its boxes.
template <std::size_t C, std::size_t B>
std::vector<PlacedShape> barrett_shapes(int link,
                                        const std::array<BarrettUrdfCylinder, C>& cylinders,
                                        const std::array<BarrettUrdfBox, B>& boxes) {
  const Pose frame = barrett_link_in_urdf(link);
  std::vector<PlacedShape> shapes;
  for (const BarrettUrdfCylinder& c : cylinders) shapes.push_back(barrett_cylinder(c, frame));
  for (const BarrettUrdfBox& box : boxes) shapes.push_back(barrett_box(box, frame));
  return shapes;
}

/// The links without a URDF mesh.
constexpr std::array<BarrettUrdfCylinder, 0> barrett_no_cylinders{};

/// The proximal and distal DH rows of one finger, driven by `dof`, with the names of the
/// corresponding joints of the BH8-280 URDF (`finger_<n>_med_joint`, `finger_<n>_dist_joint`).
constexpr std::array<JointSpec, 2> barrett_finger(int chain, int dof, std::string_view proximal,
                                                  std::string_view distal) {
  return {named(JointSpec{chain, dof, 1.0, 5.0 * barrett_deg, 0.0, 70.0 * barrett_mm, 0.0, 0.0,
                          144.0 * barrett_deg},
                proximal),
          named(JointSpec{chain, dof, 1.0 / 3.0, 40.0 * barrett_deg, 0.0, 55.0 * barrett_mm,
                          0.0, 0.0, 144.0 * barrett_deg},
                distal)};
}

/// The registry name of the Barrett hand in material M.
template <class M>
constexpr std::string_view barrett_name = "barrett";
template <>
inline constexpr std::string_view barrett_name<Metal> = "barrett-metal";
template <>
inline constexpr std::string_view barrett_name<Rubber> = "barrett-rubber";

}  // namespace detail

/// The Barrett hand with fingers and palm of material `M` (Metal or Rubber).
template <Material M>
struct Barrett {
  using material = M;
  /// Every link pushes as a point contact with friction, GraspIt!'s 8-edge cone.
  using contact_model = PointWithFriction<8>;

  static constexpr std::string_view name = detail::barrett_name<M>;
  static constexpr int dof = 4;
  static constexpr int eigengrasp_dim = 2;
  static constexpr int joint_count = 8;
  static constexpr int chain_count = 3;
  static constexpr int link_count = 9;

  /// Spread (rigid, not moved by autograsp) and the three breakaway finger DOFs.
  static constexpr std::array<DofSpec, dof> dofs{{
      {"spread", 0.0, std::numbers::pi, 0.0, DofKind::rigid},
      {"f1", 0.0, 144.0 * detail::barrett_deg, 1.0, DofKind::breakaway},
      {"f2", 0.0, 144.0 * detail::barrett_deg, 1.0, DofKind::breakaway},
      {"f3", 0.0, 144.0 * detail::barrett_deg, 1.0, DofKind::breakaway},
  }};

  /// Chain 0 (F1), chain 1 (F2): spread knuckle, proximal, distal; chain 2 (thumb F3):
  /// proximal, distal. The knuckles' alpha has opposite signs, so spread swings F1 toward
  /// +x and F2 toward -x. Joint names are the BH8-280 URDF's (`bhand_model.urdf`): its
  /// `finger_<n>_prox_joint` turns the knuckle (the spread), `_med_joint` the proximal link,
  /// `_dist_joint` the distal link; the thumb has no knuckle joint.
  static constexpr std::array<JointSpec, joint_count> joints{{
      named({0, 0, 1.0, 90.0 * detail::barrett_deg, 0.0, 50.0 * detail::barrett_mm,
             -90.0 * detail::barrett_deg, 0.0, std::numbers::pi},
            "finger_1_prox_joint"),
      detail::barrett_finger(0, 1, "finger_1_med_joint", "finger_1_dist_joint")[0],
      detail::barrett_finger(0, 1, "finger_1_med_joint", "finger_1_dist_joint")[1],
      named({1, 0, 1.0, 90.0 * detail::barrett_deg, 0.0, 50.0 * detail::barrett_mm,
             90.0 * detail::barrett_deg, 0.0, std::numbers::pi},
            "finger_2_prox_joint"),
      detail::barrett_finger(1, 2, "finger_2_med_joint", "finger_2_dist_joint")[0],
      detail::barrett_finger(1, 2, "finger_2_med_joint", "finger_2_dist_joint")[1],
      detail::barrett_finger(2, 3, "finger_3_med_joint", "finger_3_dist_joint")[0],
      detail::barrett_finger(2, 3, "finger_3_med_joint", "finger_3_dist_joint")[1],
  }};

  /// F1 at T(25, 0, -1) Ry(180 deg), F2 at T(-25, 0, -1), the thumb at
  /// T(0, -50, -1) Ry(-90 deg) Rz(-90 deg) (mm).
  static constexpr std::array<ChainSpec, chain_count> chains{{
      {{0.025, 0.0, -0.001}, {-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0}},
      {{-0.025, 0.0, -0.001}, {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}},
      {{0.0, -0.050, -0.001}, {0.0, 0.0, -1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0}},
  }};

  /// Palm, then per finger its links root to tip (the URDF's bodies, see the file comment);
  /// the distal links may fold onto the palm.
  static std::vector<LinkSpec> links() {
    using namespace detail;
    const auto knuckle = [](int link) {
      return barrett_shapes(link, barrett_urdf_knuckle_cylinders, barrett_urdf_knuckle_boxes);
    };
    const auto proximal = [](int link) {
      return barrett_shapes(link, barrett_no_cylinders, barrett_urdf_proximal_boxes);
    };
    const auto distal = [](int link) {
      return barrett_shapes(link, barrett_no_cylinders, barrett_urdf_distal_boxes);
    };
    const auto link = [](std::string_view name, int chain, int joint,
                         std::vector<PlacedShape> shapes, bool palm) {
      return LinkSpec{name, chain, joint, std::move(shapes), LinkContact::point, M::mu, palm};
    };
    return {
        link("palm", -1, -1,
             barrett_shapes(0, barrett_urdf_palm_cylinders, barrett_urdf_palm_boxes), false),
        link("f1_knuckle", 0, 0, knuckle(1), false),
        link("f1_proximal", 0, 1, proximal(2), false),
        link("f1_distal", 0, 2, distal(3), true),
        link("f2_knuckle", 1, 3, knuckle(4), false),
        link("f2_proximal", 1, 4, proximal(5), false),
        link("f2_distal", 1, 5, distal(6), true),
        link("f3_proximal", 2, 6, proximal(7), false),
        link("f3_distal", 2, 7, distal(8), true),
    };
  }

  /// EG0: pure spread; EG1: the three fingers together (normalised on load as GraspIt!
  /// does, 1/sqrt(3) each).
  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() {
    Eigen::Matrix<double, dof, eigengrasp_dim> e;
    e << 1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0;
    return e;
  }

  /// Spread 1.13 rad, fingers 0.79 rad (barrett_eigen.xml).
  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() {
    return Eigen::Matrix<double, dof, 1>(1.13, 0.79, 0.79, 0.79);
  }

  /// GraspIt!'s amplitude range, [-4, 4] for both (`PostureStateEigen`'s, as barrett_eigen.xml
  /// gives no `<Limits>`): the paper's searches, kept rather than the DOFs' reach.
  static std::array<AmplitudeRange, eigengrasp_dim> eigengrasp_amplitude_ranges() {
    return {{{-4.0, 4.0}, {-4.0, 4.0}}};
  }

  /// The palm centre facing +z (the identity).
  static Pose approach_frame() { return Pose::Identity(); }

  /// The fingertip pads, GraspIt!'s fingertip virtual contacts: (1.0, 9.73, 0) mm in each
  /// distal link's frame.
  static std::array<Vec3, chain_count> fingertips() {
    const Vec3 pad = detail::barrett_mm * Vec3(1.0, 9.73, 0.0);
    return {pad, pad, pad};
  }
};

static_assert(HandModel<Barrett<Metal>> && HandModel<Barrett<Rubber>>);

}  // namespace graspdb
