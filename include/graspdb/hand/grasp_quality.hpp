#pragma once
/// \file
/// The quality of a hand's grasp: each contact's wrenches under the contact model its hand
/// names for its link (`contact_model`, or `soft_contact_model` for soft links), with torques
/// about the object's centre of mass divided by its maximum radius (GraspIt!'s convention),
/// then epsilon, volume and form closure (quality/grasp_quality.hpp).

#include <span>
#include <vector>

#include "graspdb/contact/wrenches.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/scratch.hpp"
#include "graspdb/quality/grasp_quality.hpp"

namespace graspdb {

/// The wrench frame of an object: its centre and its maximum radius.
inline WrenchFrame wrench_frame_of(const Object& object) noexcept {
  return {object.center(), object.max_radius()};
}

/// Replaces `out` by the wrenches of `contacts`, contact after contact. Each contact's `link`
/// indexes `hand`'s links and selects the model: `H::soft_contact_model` for a soft link,
/// else `H::contact_model` (for the shipped hands 8 wrenches per point contact, 20 per soft
/// finger).
template <HandModel H>
void grasp_wrenches([[maybe_unused]] const Hand<H>& hand, std::span<const Contact> contacts,
                    const WrenchFrame& frame, std::vector<Wrench>& out) {
  out.clear();
  for (const Contact& c : contacts) {
    const std::span<const Contact> one(&c, 1);
    if constexpr (HasSoftContactModel<H>) {
      if (c.link >= 0 && c.link < Hand<H>::link_count && hand.link(c.link).contact == LinkContact::soft) {
        append_wrenches(typename H::soft_contact_model{}, one, frame, out);
        continue;
      }
    }
    append_wrenches(typename H::contact_model{}, one, frame, out);
  }
}

/// Epsilon, volume and form closure of `contacts` on `object` (uses `scratch.wrenches` and
/// `scratch.quality`).
template <HandModel H>
GraspQuality hand_grasp_quality(const Hand<H>& hand, const Object& object,
                                std::span<const Contact> contacts, HandScratch<H>& scratch,
                                VolumePolicy policy = VolumePolicy::if_form_closure) {
  grasp_wrenches(hand, contacts, wrench_frame_of(object), scratch.wrenches);
  return grasp_quality(scratch.wrenches, scratch.quality, policy);
}

}  // namespace graspdb
