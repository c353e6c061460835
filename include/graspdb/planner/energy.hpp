#pragma once
/// \file
/// The eigengrasp planner's search energies (GraspIt!'s `energy/*.cpp`; lower is better), as
/// policies: each is a small object built once per hand and called as
/// `energy(hand, object, state, scratch)`. Distances are in metres: GraspIt!'s constants,
/// written for millimetres, are rescaled (50 mm -> 0.05 m). Where the contact energy steers
/// GraspIt!'s default schedule (the guided energy) it is reported in millimetres, the unit
/// that schedule's ERR_ADJ = 1e-6 was tuned for.
///
/// - `ContactEnergy`: the mean over the virtual contacts of d + 0.05 (1 - n . p / |p|), with
///   p the vector from the contact to the nearest object point and n its outward normal.
/// - `PotentialQualityEnergy`: each virtual contact within 5 cm facing the object
///   (cos >= 0.7) weighs its friction cone by cos(pi d / 0.05) + 1; with at least 3 weighing
///   more than 0.25, minus the epsilon of their 3-D force space; else +1.
/// - `GuidedEnergy` (the parent's): the potential quality when it is negative, else the
///   contact energy, so the search is pulled toward the object until it finds closure.
/// - `AutograspEnergy` (the children's): approach up to 3 cm (back to the start unless the
///   palm touched), autograsp, and -(30 volume + 100 epsilon) (GraspIt!'s STRICT_AUTO_GRASP;
///   1e8 for no quality, and for a start that interpenetrates the object, which is never
///   closed), or with `ChildQuality::epsilon`, -100 epsilon from the fast exact epsilon alone
///   (no hull).

#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "graspdb/collision/closest_point.hpp"
#include "graspdb/contact/contact.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/develop_grasp.hpp"
#include "graspdb/hand/virtual_contacts.hpp"
#include "graspdb/quality/force_epsilon.hpp"
#include "graspdb/quality/grasp_quality.hpp"

namespace graspdb {

namespace detail {

/// A virtual contact in the object frame and its nearest object point.
struct PlacedVirtualContact {
  Vec3 point, normal, to_object;
  double distance = 0.0;
  double mu = 0.0;
};

template <HandModel H>
PlacedVirtualContact place_virtual_contact(const VirtualContact& vc, const Object& object,
                                           const HandScratch<H>& scratch) noexcept {
  const Pose& link = scratch.world_links[static_cast<std::size_t>(vc.link)];
  PlacedVirtualContact out;
  out.point = link * vc.point;
  out.normal = link.linear() * vc.normal;
  out.mu = vc.mu;
  const auto surface = closest_point(object.tree(), out.point);
  if (surface) {
    out.to_object = surface->point - out.point;
    out.distance = surface->distance;
  } else {
    out.to_object = Vec3::Zero();
    out.distance = std::numeric_limits<double>::infinity();
  }
  return out;
}

/// cos of the angle between the contact's normal and the direction to the object (1 when on it).
inline double facing(const PlacedVirtualContact& c) noexcept {
  return c.distance > 0.0 ? c.normal.dot(c.to_object) / c.distance : 1.0;
}

}  // namespace detail

template <HandModel H>
class ContactEnergy {
 public:
  explicit ContactEnergy(const Hand<H>& hand) : contacts_(virtual_contacts(hand)) {}

  double operator()(const Hand<H>& hand, const Object& object, const HandState<H>& state,
                    HandScratch<H>& scratch) const {
    place_links(hand, state, scratch);
    double sum = 0.0;
    for (const VirtualContact& vc : contacts_) {
      const auto c = detail::place_virtual_contact(vc, object, scratch);
      sum += c.distance + 0.05 * (1.0 - detail::facing(c));
    }
    return contacts_.empty() ? 0.0 : sum / static_cast<double>(contacts_.size());
  }

  std::span<const VirtualContact> contacts() const noexcept { return contacts_; }

 private:
  std::vector<VirtualContact> contacts_;
};

template <HandModel H>
class PotentialQualityEnergy {
 public:
  explicit PotentialQualityEnergy(const Hand<H>& hand) : contacts_(virtual_contacts(hand)) {}

  double operator()(const Hand<H>& hand, const Object& object, const HandState<H>& state,
                    HandScratch<H>& scratch) const {
    place_links(hand, state, scratch);
    scratch.forces.clear();
    int counted = 0;
    for (const VirtualContact& vc : contacts_) {
      const auto c = detail::place_virtual_contact(vc, object, scratch);
      const double cosine = detail::facing(c);
      if (cosine < 0.7 || c.distance > 0.05) continue;
      const double weight = std::cos(std::numbers::pi * c.distance / 0.05) + 1.0;
      if (weight <= 0.25) continue;
      ++counted;
      // The cone about the pushing direction, GraspIt!'s VC tangents: tX = (0,1,0) x n.
      Vec3 tx = Vec3::UnitY().cross(c.normal);
      if (tx.norm() < 1e-9) tx = Vec3::UnitX().cross(c.normal);
      tx.normalize();
      const Vec3 ty = c.normal.cross(tx);
      for (int e = 0; e < 8; ++e) {
        const double angle = 2.0 * std::numbers::pi * e / 8.0;
        scratch.forces.push_back(weight * (c.normal + c.mu * (std::cos(angle) * tx + std::sin(angle) * ty)));
      }
    }
    if (counted < 3) return 1.0;
    const ForceEpsilon e = force_space_epsilon(scratch.forces);
    return e.inside ? -e.epsilon : 1.0;
  }

 private:
  std::vector<VirtualContact> contacts_;
};

/// The parent's energy: potential quality when negative, else the contact energy in
/// millimetres (GraspIt!'s units for its default schedule).
template <HandModel H>
class GuidedEnergy {
 public:
  explicit GuidedEnergy(const Hand<H>& hand) : contact_(hand), quality_(hand) {}

  double operator()(const Hand<H>& hand, const Object& object, const HandState<H>& state,
                    HandScratch<H>& scratch) const {
    const double q = quality_(hand, object, state, scratch);
    return q <= 0.0 ? q : 1000.0 * contact_(hand, object, state, scratch);
  }

 private:
  ContactEnergy<H> contact_;
  PotentialQualityEnergy<H> quality_;
};

/// Which quality the children's energy uses.
enum class ChildQuality {
  /// GraspIt!'s: -(30 volume + 100 epsilon), both from the Qhull hull (milliseconds).
  graspit,
  /// -100 epsilon from the fast exact epsilon alone (tens of microseconds).
  epsilon,
};

/// The children's energy and the planner's grasp evaluation.
template <HandModel H>
class AutograspEnergy {
 public:
  explicit AutograspEnergy(ChildQuality quality = ChildQuality::epsilon,
                           double approach_distance = 0.03)
      : quality_(quality), approach_(approach_distance) {}

  /// Approaches, closes and rates `state`: `develop_grasp` with an approach of
  /// `approach_distance`, closing there only when the palm touched. `full` asks for both
  /// qualities whatever the energy's choice (for stored grasps).
  DevelopedGrasp<H> develop(const Hand<H>& hand, const Object& object, const HandState<H>& state,
                            HandScratch<H>& scratch, bool full = false) const {
    DevelopOptions options;
    options.approach_distance = approach_;
    options.close_at = CloseAt::palm_contact_else_start;
    options.volume = full || quality_ == ChildQuality::graspit ? VolumePolicy::always : VolumePolicy::skip;
    return develop_grasp(hand, state, object, scratch, options);
  }

  /// The energy of an outcome.
  double energy(const GraspQuality& q) const noexcept {
    const double eps = q.form_closure ? std::max(q.epsilon, 0.0) : 0.0;
    const double e = quality_ == ChildQuality::graspit ? -(30.0 * q.volume + 100.0 * eps) : -100.0 * eps;
    return e == 0.0 ? 1e8 : e;
  }

  double operator()(const Hand<H>& hand, const Object& object, const HandState<H>& state,
                    HandScratch<H>& scratch) const {
    return energy(develop(hand, object, state, scratch).quality);
  }

  ChildQuality quality() const noexcept { return quality_; }

 private:
  ChildQuality quality_;
  double approach_;
};

}  // namespace graspdb
