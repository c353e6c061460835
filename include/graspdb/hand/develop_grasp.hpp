#pragma once
/// \file
/// `develop_grasp`: the one grasp pipeline. From a start (a pre-grasp), approach the object
/// along the approach direction until contact, close the hand (autograsp), collect the
/// contacts and rate them: GraspIt!'s `approachToContact`, `autoGrasp`, then the quality of the
/// contacts found. The eigengrasp planner's search energy, the database planner's transfer
/// and the CLI's `grasp` all run it, each with its own options.
///
/// A start that already interpenetrates the object is reported as such and never closed or
/// rated: closing from inside the object finds "contacts" where the links cross its surface
/// and rates them as a grasp (GraspIt!'s own pre-grasps replayed on the bunny closed that way
/// to 13-28 contacts and form closure with epsilon up to 0.06).

#include <cstdint>
#include <vector>

#include "graspdb/contact/contact.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/hand/scratch.hpp"
#include "graspdb/quality/grasp_quality.hpp"

namespace graspdb {

/// Where `develop_grasp` closes the hand, given how the approach ended.
enum class CloseAt : std::uint8_t {
  /// Where the approach stopped, touching or not (the CLI's `grasp`).
  approach_end,
  /// Where the approach stopped if the palm touched the object, else back at the start
  /// (the eigengrasp planner's search energy, GraspIt!'s
  /// `StrictAutoGraspEnergy::approachAutograspQualityEnergy`).
  palm_contact_else_start,
  /// Where the approach stopped if any link touched the object; an approach that touched
  /// nothing ends the pipeline there (`DevelopStatus::approach_missed`; the database planner).
  contact_else_stop,
};

/// How a development ended.
enum class DevelopStatus : std::uint8_t {
  /// Approached, closed and rated; the closed hand touches the object.
  ok,
  /// The start interpenetrates the object: the hand was not moved, closed or rated.
  start_in_collision,
  /// The approach touched nothing and `CloseAt::contact_else_stop` asked for contact: the
  /// hand was not closed or rated.
  approach_missed,
  /// Closed without touching the object (a start that misses it): no contacts, so the
  /// qualities are those of an empty set (0, `QualityStatus::too_few_wrenches`).
  no_contact,
};

/// Settings of `develop_grasp`.
struct DevelopOptions {
  /// The farthest the hand approaches along its approach direction (m).
  double approach_distance = 0.5;
  CloseAt close_at = CloseAt::approach_end;
  /// Tolerances of the approach.
  HandMotionOptions motion;
  AutograspOptions autograsp;
  /// When to pay for the volume quality (a Qhull hull).
  VolumePolicy volume = VolumePolicy::always;
};

/// A developed grasp, owned: nothing in it refers to the scratch.
template <HandModel H>
struct DevelopedGrasp {
  DevelopStatus status = DevelopStatus::ok;
  /// Where the hand closed from (the start when it did not close or `CloseAt` sent it back).
  HandState<H> approached;
  /// The approach as `approach_until_contact` reported it: how far it moved the hand (m) and
  /// whether it ended touching the object.
  double approach_distance = 0.0;
  bool approach_contact = false;
  /// The closed hand (`approached` when it did not close).
  HandState<H> closed;
  /// The contacts of the closed hand with the object (inward normals, link indices).
  std::vector<Contact> contacts;
  /// Epsilon, volume (per `DevelopOptions::volume`) and form closure of `contacts`; zero when
  /// the hand was not closed.
  GraspQuality quality;
};

/// Approaches, closes and rates `start` on `object` (see the file comment). Uses `scratch`
/// for its work only: the result is owned. Throws `Error` for invalid motion options or
/// approach distance.
template <HandModel H>
DevelopedGrasp<H> develop_grasp(const Hand<H>& hand, const HandState<H>& start,
                                const Object& object, HandScratch<H>& scratch,
                                const DevelopOptions& options = {}) {
  DevelopedGrasp<H> out;
  const ApproachResult<H> approach =
      approach_until_contact(hand, start, object, options.approach_distance, scratch, options.motion);
  out.approach_distance = approach.distance;
  out.approach_contact = approach.contact;
  out.approached = start;
  out.closed = start;
  if (approach.started_in_collision) {
    out.status = DevelopStatus::start_in_collision;
    return out;
  }
  switch (options.close_at) {
    case CloseAt::approach_end:
      out.approached = approach.state;
      break;
    case CloseAt::palm_contact_else_start:
      if (approach.contact && approach.link == 0) out.approached = approach.state;
      break;
    case CloseAt::contact_else_stop:
      out.approached = approach.state;
      if (!approach.contact) {
        out.closed = approach.state;
        out.status = DevelopStatus::approach_missed;
        return out;
      }
      break;
  }
  const AutograspResult<H> closed = autograsp(hand, out.approached, object, scratch, options.autograsp);
  out.closed = closed.state;
  out.contacts.assign(closed.contacts.begin(), closed.contacts.end());
  out.quality = hand_grasp_quality(hand, object, out.contacts, scratch, options.volume);
  out.status = out.contacts.empty() ? DevelopStatus::no_contact : DevelopStatus::ok;
  return out;
}

}  // namespace graspdb
