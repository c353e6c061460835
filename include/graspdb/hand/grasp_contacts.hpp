#pragma once
/// \file
/// The contact set of a hand posture: every place where a link is within the contact
/// threshold of the object (GraspIt!'s 0.1 mm), as contacts on the object with the inward
/// normal, the link's friction and the link's index, built as GraspIt! builds them:
/// - the normal is the direction between the nearest points, from the link to the object
///   (a link touching a triangle only at its edge pushes along that direction, not along
///   the triangle's face normal); the face normal only when the gap is below 1e-7 m;
/// - where a flat face of a link shape lies flush on the object, the contacts of the
///   triangles there are replaced by the corners of the face's contact patch
///   (collision/contact_patch.hpp), so a flat pad on a flat face resists torques as a real
///   pad does;
/// - contacts of one link closer than 3 mm on both bodies are merged, keeping the nearer pair
///   (CONTACT_DUPLICATE_THRESHOLD);
/// - contacts of one link with the same normal (dot > 1 - 1e-3), such as a flat link face on
///   a flat object face, are replaced by the corners of their convex hull in the contact plane
///   (`compactContactSet`): the same wrench space, with far fewer wrenches to hull.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "graspdb/collision/contact_patch.hpp"
#include "graspdb/collision/contacts.hpp"
#include "graspdb/contact/contact.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/scratch.hpp"

namespace graspdb {

namespace detail {

/// Replaces every group of contacts from index `first` on whose normals agree (dot > 1 -
/// 1e-3) by the vertices of the group's 2-D convex hull in the plane normal to the group's
/// first normal (Andrew's monotone chain); groups of up to 3 are kept as they are.
inline void compact_coplanar(std::vector<Contact>& contacts, std::size_t first,
                             std::vector<std::size_t>& order) {
  std::size_t start = first;
  while (start < contacts.size()) {
    // Gather the group of contacts[start] at positions start..end.
    std::size_t end = start + 1;
    for (std::size_t i = start + 1; i < contacts.size(); ++i) {
      if (contacts[i].normal.dot(contacts[start].normal) > 1.0 - 1e-3) std::swap(contacts[i], contacts[end++]);
    }
    const std::size_t n = end - start;
    if (n <= 3) {
      start = end;
      continue;
    }
    const Vec3 u = contacts[start].frame.col(0), v = contacts[start].frame.col(1);
    const auto uv = [&](std::size_t i) { return Eigen::Vector2d(contacts[i].point.dot(u), contacts[i].point.dot(v)); };
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = start + i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const auto pa = uv(a), pb = uv(b);
      return pa.x() < pb.x() || (pa.x() == pb.x() && pa.y() < pb.y());
    });
    const auto cross = [&](std::size_t o, std::size_t a, std::size_t b) {
      const auto po = uv(o), pa = uv(a), pb = uv(b);
      return (pa.x() - po.x()) * (pb.y() - po.y()) - (pa.y() - po.y()) * (pb.x() - po.x());
    };
    std::vector<std::size_t> hull;
    hull.reserve(2 * n);
    for (std::size_t idx = 0; idx < n; ++idx) {
      while (hull.size() >= 2 && cross(hull[hull.size() - 2], hull.back(), order[idx]) <= 1e-18) hull.pop_back();
      hull.push_back(order[idx]);
    }
    const std::size_t lower = hull.size() + 1;
    for (std::size_t idx = n - 1; idx-- > 0;) {
      while (hull.size() >= lower && cross(hull[hull.size() - 2], hull.back(), order[idx]) <= 1e-18) hull.pop_back();
      hull.push_back(order[idx]);
    }
    hull.pop_back();
    std::vector<Contact> kept;
    kept.reserve(hull.size());
    for (const std::size_t i : hull) kept.push_back(contacts[i]);
    contacts.erase(contacts.begin() + static_cast<std::ptrdiff_t>(start),
                   contacts.begin() + static_cast<std::ptrdiff_t>(end));
    contacts.insert(contacts.begin() + static_cast<std::ptrdiff_t>(start), kept.begin(), kept.end());
    start += kept.size();
  }
}

}  // namespace detail

/// Contact search settings (m).
struct ContactSearchOptions {
  double threshold = 1e-4;
  double merge_distance = 3e-3;
  /// Contact patches on flush flat faces; off, a face gives its nearest points only.
  bool patches = true;
};

/// Replaces `scratch.contacts` by the contacts of the links at their poses in
/// `scratch.world_links` (set by `place_links` or a motion), link by link in link order; links
/// whose contacts do not count in a grasp (`LinkSpec::counts_in_grasp`) have none.
template <HandModel H>
void find_grasp_contacts(const Hand<H>& hand, const Object& object, HandScratch<H>& scratch,
                         const ContactSearchOptions& options = {}) {
  scratch.contacts.clear();
  const double merge2 = options.merge_distance * options.merge_distance;
  const Aabb object_box = object.tree().bounds().inflated(options.threshold);
  for (int k = 0; k < Hand<H>::link_count; ++k) {
    if (!hand.link(k).counts_in_grasp) continue;
    scratch.link_contacts.clear();
    const auto [first, last] = hand.link_shapes(k);
    for (int s = first; s < last; ++s) {
      const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(s)];
      const Pose pose = scratch.world_links[static_cast<std::size_t>(k)] * placed.offset;
      if (!world_bounds(placed.shape, pose).overlaps(object_box)) continue;
      find_contacts(object.tree(), placed.shape, pose, options.threshold, scratch.mesh_contacts);
      if (options.patches) {
        patch_flush_contacts(object.tree(), placed.shape, pose, options.threshold, scratch.mesh_contacts,
                             scratch.patch);
      }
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
    const std::size_t first_contact = scratch.contacts.size();
    for (const MeshContact& m : scratch.link_contacts) {
      const Vec3 between = m.object_point - m.shape_point;
      const Vec3 normal = m.distance > 1e-7 ? Vec3(between / between.norm()) : m.normal;
      scratch.contacts.push_back(make_contact(m.object_point, normal, hand.link(k).mu, k));
    }
    detail::compact_coplanar(scratch.contacts, first_contact, scratch.hull_order);
  }
}

}  // namespace graspdb
