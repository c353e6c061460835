#pragma once
/// \file
/// The Barrett hand (BH8-262 as GraspIt!'s `Barrett.xml`, the model the CGDB used), in metres:
/// 4 DOFs (spread, and the closing of fingers F1, F2 and the thumb F3), two knuckle links
/// that spread symmetrically, and on every finger a proximal and a distal link coupled as
/// `theta_proximal = q + 5 deg`, `theta_distal = q / 3 + 40 deg`, with the breakaway clutch
/// letting the distal link close on after the proximal one is stopped. The material policy
/// sets the fingers' and palm's friction: `Barrett<Metal>` (mu 0.4), `Barrett<Rubber>` (1.0).
///
/// Geometry: every link is the box bounding its GraspIt! body (the vertex lists of
/// `models/robots/Barrett/iv/*.iv`, referenced by `models/robots/Barrett/Barrett.xml`), in the
/// same link frame, so the fingers close onto the palm's working surface (z = 0, the approach
/// direction +z) as the real hand does. The palm is its bounding box below the working surface
/// (x +-44.5 mm, y -64.4 .. 44.5 mm, z -82.9 .. 0 mm); its knuckle bosses, which rise 12.8 mm
/// at the finger roots, are covered by the knuckle links. Boxes are larger than the rounded
/// bodies they stand for, so contacts form slightly early (by at most a few millimetres at the
/// rounded edges), never late.

#include <array>
#include <numbers>
#include <string_view>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/hand/concepts.hpp"
#include "graspdb/hand/material.hpp"
#include "graspdb/hand/spec.hpp"

namespace graspdb {

namespace detail {

constexpr double barrett_deg = std::numbers::pi / 180.0;
constexpr double barrett_mm = 1e-3;

/// A box given by its extent in a link frame (mm), as a shape placed in that frame.
inline PlacedShape barrett_box(double x0, double x1, double y0, double y1, double z0, double z1) {
  Pose offset = Pose::Identity();
  offset.translation() = 0.5 * barrett_mm * Vec3(x0 + x1, y0 + y1, z0 + z1);
  return {Box(0.5 * barrett_mm * Vec3(x1 - x0, y1 - y0, z1 - z0)), offset};
}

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

  /// Palm, then per finger its links root to tip; the distal links may fold onto the palm.
  static std::vector<LinkSpec> links() {
    using detail::barrett_box;
    const auto knuckle = [] { return barrett_box(-61.9, 14.4, -33.5, 13.8, -12.4, 12.4); };
    const auto proximal = [] { return barrett_box(-84.0, 7.7, -11.8, 15.0, -9.5, 9.4); };
    const auto distal = [] { return barrett_box(-65.5, 2.0, -9.1, 10.7, -11.5, 11.5); };
    const auto link = [](std::string_view name, int chain, int joint, PlacedShape shape,
                         bool palm) {
      return LinkSpec{name, chain, joint, {std::move(shape)}, LinkContact::point, M::mu, palm};
    };
    return {
        link("palm", -1, -1, barrett_box(-44.5, 44.5, -64.4, 44.5, -82.9, 0.0), false),
        link("f1_knuckle", 0, 0, knuckle(), false),
        link("f1_proximal", 0, 1, proximal(), false),
        link("f1_distal", 0, 2, distal(), true),
        link("f2_knuckle", 1, 3, knuckle(), false),
        link("f2_proximal", 1, 4, proximal(), false),
        link("f2_distal", 1, 5, distal(), true),
        link("f3_proximal", 2, 6, proximal(), false),
        link("f3_distal", 2, 7, distal(), true),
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
