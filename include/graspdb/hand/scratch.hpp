#pragma once
/// \file
/// `HandScratch<H>`: the mutable working memory of the hand algorithms (collision checks,
/// motions, autograsp, contact search). Make one per thread and reuse it: after the first
/// calls have grown its buffers, the algorithms allocate nothing.

#include <cstddef>
#include <vector>

#include "graspdb/collision/advance.hpp"
#include "graspdb/collision/contact_patch.hpp"
#include "graspdb/collision/mesh_contact.hpp"
#include "graspdb/contact/contact.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/quality/scratch.hpp"

namespace graspdb {

template <HandModel H>
struct HandScratch {
  /// Link poses in the palm frame, then in the object frame, of the last posture evaluated.
  typename Hand<H>::LinkPoses palm_links;
  typename Hand<H>::LinkPoses world_links;
  /// The motions' conservative advancement (collision/advance.hpp): its working memory, and
  /// the speed bound of each link, then of each link pair tested for self-collision.
  AdvanceScratch advance;
  std::vector<double> advance_speed;
  /// Contact search results of one shape, and the contacts of one grasp.
  std::vector<MeshContact> mesh_contacts;
  std::vector<MeshContact> link_contacts;
  std::vector<Contact> contacts;
  std::vector<std::size_t> hull_order;
  /// The contact patches' working memory.
  ContactPatchScratch patch;
  std::vector<Wrench> wrenches;
  /// Friction-cone forces of virtual contacts (the planners' potential-quality energy).
  std::vector<Vec3> forces;
  QualityScratch quality;
};

}  // namespace graspdb
