#pragma once
/// \file
/// The contact set of a hand posture: every place where a link is within the contact
/// threshold of the object (GraspIt!'s 0.1 mm), as contacts on the object with the inward
/// normal, the link's friction and the link's index. Contacts of one link closer than 3 mm
/// on both bodies are merged, keeping the nearer pair (GraspIt!'s CONTACT_DUPLICATE_THRESHOLD).

#include <cmath>
#include <cstddef>
#include <vector>

#include "graspdb/collision/contacts.hpp"
#include "graspdb/contact/contact.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/scratch.hpp"

namespace graspdb {

/// Contact search settings (m).
struct ContactSearchOptions {
  double threshold = 1e-4;
  double merge_distance = 3e-3;
};

/// Replaces `scratch.contacts` by the contacts of the links at their poses in
/// `scratch.world_links` (set by `place_links` or a motion), link by link in link order.
template <HandModel H>
void find_grasp_contacts(const Hand<H>& hand, const Object& object, HandScratch<H>& scratch,
                         const ContactSearchOptions& options = {}) {
  scratch.contacts.clear();
  const double merge2 = options.merge_distance * options.merge_distance;
  const Aabb object_box = object.tree().bounds().inflated(options.threshold);
  for (int k = 0; k < Hand<H>::link_count; ++k) {
    scratch.link_contacts.clear();
    const auto [first, last] = hand.link_shapes(k);
    for (int s = first; s < last; ++s) {
      const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(s)];
      const Pose pose = scratch.world_links[static_cast<std::size_t>(k)] * placed.offset;
      if (!world_bounds(placed.shape, pose).overlaps(object_box)) continue;
      find_contacts(object.tree(), placed.shape, pose, options.threshold, scratch.mesh_contacts);
      for (const MeshContact& m : scratch.mesh_contacts) {
        bool merged = false;
        for (MeshContact& kept : scratch.link_contacts) {
          if ((kept.object_point - m.object_point).squaredNorm() > merge2 ||
              (kept.shape_point - m.shape_point).squaredNorm() > merge2) {
            continue;
          }
          if (m.distance < kept.distance) kept = m;
          merged = true;
          break;
        }
        if (!merged) scratch.link_contacts.push_back(m);
      }
    }
    for (const MeshContact& m : scratch.link_contacts) {
      scratch.contacts.push_back(make_contact(m.object_point, m.normal, hand.link(k).mu, k));
    }
  }
}

}  // namespace graspdb
