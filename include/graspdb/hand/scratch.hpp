#pragma once
/// \file
/// `HandScratch<H>`: the mutable working memory of the hand algorithms (collision checks,
/// motions, autograsp, contact search). Make one per thread and reuse it: after the first
/// calls have grown its buffers, the algorithms allocate nothing.

#include <array>
#include <vector>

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
  /// Per link: the last gap found and the parameter at which it was found (motion queries).
  std::array<double, Hand<H>::link_count> gap{};
  std::array<double, Hand<H>::link_count> gap_at{};
  /// Per link pair tested for self-collision: the same.
  std::vector<double> pair_gap, pair_gap_at;
  /// Per link and pair: within the tolerance at the start of a motion that opens it.
  std::vector<char> separating;
  /// Contact search results of one shape, and the contacts of one grasp.
  std::vector<MeshContact> mesh_contacts;
  std::vector<MeshContact> link_contacts;
  std::vector<Contact> contacts;
  std::vector<std::size_t> hull_order;
  std::vector<Wrench> wrenches;
  /// Friction-cone forces of virtual contacts (the planners' potential-quality energy).
  std::vector<Vec3> forces;
  QualityScratch quality;
};

}  // namespace graspdb
