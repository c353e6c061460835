#pragma once
/// \file
/// Contact patches: where a flat face of a link lies flush against the object, the contacts
/// there are the corners of the polygon in which the face overlaps the object's surface, as
/// GraspIt! makes of coplanar contacts. The nearest-point search (contacts.hpp) gives one
/// point per triangle; a flat pad pressed on a flat face then yields one or two points, and two
/// opposed pads with point contacts cannot resist a torque about the line between them. The
/// patch's corners can.
///
/// A face is flush with a triangle when the face's outward normal and the triangle's inward
/// normal make at most `flush_face_angle`; the patch piece on that triangle is the face,
/// projected on the triangle's plane along its normal, clipped to the triangle and to where the
/// gap between face and plane is within the contact threshold (either side). The patch is the
/// convex hull of the pieces' corners over every flush triangle (in the face's plane), and its
/// contacts are the hull's corners: on a box face, the overlap polygon; on a faceted
/// cylinder, a thin strip along the facet or along the edge line, with its end points.
///
/// Flat faces: a `Box`'s six and a `ConvexPolytope`'s hull faces (margins included: a face
/// moves out by the margin). Spheres, capsules and cylinders have none here.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "graspdb/collision/detail/patch_polygon.hpp"
#include "graspdb/collision/detail/shape_triangle.hpp"
#include "graspdb/collision/detail/traversal.hpp"
#include "graspdb/collision/mesh_contact.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/geometry/aabb_tree.hpp"
#include "graspdb/geometry/convex_shapes.hpp"

namespace graspdb {

/// The largest angle (rad, about 5.7 degrees) between a link face's outward normal and a
/// triangle's inward normal for the face to count as flush with it. A pad on the edge line of
/// a 64-facet cylinder meets two facets tilted by pi / 64 (2.8 degrees) each.
inline constexpr double flush_face_angle = 0.1;

namespace detail {

/// One face's patch among a shape's: its plane (a point and the outward normal) and its
/// corners' range in `ContactPatchScratch::patch`.
struct FacePatch {
  Vec3 origin;
  Vec3 outward;
  std::size_t first;
  std::size_t last;
};

}  // namespace detail

/// The working memory of the patch search. Reuse one per thread: after the first calls it
/// allocates nothing.
struct ContactPatchScratch {
  /// The flush face at work, in the shape's frame and in the object's.
  std::vector<Vec3> local_face;
  std::vector<Vec3> face;
  /// A piece being clipped, its pieces' corners, the hull's working lists.
  std::vector<detail::PatchVertex> polygon;
  std::vector<detail::PatchVertex> clipped;
  std::vector<MeshContact> corners;
  std::vector<std::size_t> order;
  std::vector<std::size_t> hull;
  /// The faces examined, and the patches, their corners and triangles of one shape.
  std::vector<int> faces_done;
  std::vector<detail::FacePatch> faces;
  std::vector<MeshContact> patch;
  std::vector<std::uint32_t> triangles;
};

namespace detail {

/// The face of `box` whose outward normal is nearest the unit direction `d` (local frame),
/// when it is within `cos_max` (the cosine of the angle): its index (2 axis + side), its
/// corners in `corners` and its normal in `normal`; else -1.
inline int flush_face(const Box& box, const Vec3& d, double cos_max, std::vector<Vec3>& corners,
                      Vec3& normal) {
  int axis = 0;
  d.cwiseAbs().maxCoeff(&axis);
  if (std::abs(d[axis]) < cos_max) return -1;
  const double side = d[axis] > 0.0 ? 1.0 : -1.0;
  const Vec3& h = box.half_extents();
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  corners.clear();
  for (const auto& [s1, s2] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
    Vec3 c;
    c[axis] = side * (h[axis] + box.margin());
    c[a1] = s1 * h[a1];
    c[a2] = s2 * h[a2];
    corners.push_back(c);
  }
  normal = side * Vec3::Unit(axis);
  return 2 * axis + (side > 0.0 ? 1 : 0);
}

/// `flush_face` over a polytope's hull faces.
inline int flush_face(const ConvexPolytope& polytope, const Vec3& d, double cos_max,
                      std::vector<Vec3>& corners, Vec3& normal) {
  int best = -1;
  double best_cos = cos_max;
  for (std::size_t f = 0; f < polytope.face_count(); ++f) {
    const double c = polytope.face_normal(f).dot(d);
    if (c >= best_cos) best_cos = c, best = static_cast<int>(f);
  }
  if (best < 0) return -1;
  normal = polytope.face_normal(static_cast<std::size_t>(best));
  corners.clear();
  for (const std::uint32_t v : polytope.face_corners(static_cast<std::size_t>(best))) {
    corners.push_back(polytope.vertices()[v] + polytope.margin() * normal);
  }
  return best;
}

/// Shapes without flat faces.
template <ConvexShape S>
int flush_face(const S&, const Vec3&, double, std::vector<Vec3>&, Vec3&) {
  return -1;
}

}  // namespace detail

/// Appends to `out` the contact patch of one flat face: `face` its corners (object frame, a
/// convex polygon in any winding), `outward` its outward unit normal, `threshold` (m) the
/// largest gap either side. Each corner is a contact as `find_contacts` gives them: the point
/// on the object's triangle, the face's point above it, the triangle's inward normal, the
/// signed gap and the triangle's index. Appends the indices of the triangles that gave a
/// piece to `scratch.triangles`; returns the number of corners appended (0: not flush).
/// Throws `Error` unless the threshold is finite and non-negative and the face has 3 corners
/// or more. Safe from many threads on one tree, each with its own scratch and output.
inline std::size_t append_face_patch(const AabbTree& tree, std::span<const Vec3> face,
                                     const Vec3& outward, double threshold,
                                     ContactPatchScratch& scratch, std::vector<MeshContact>& out) {
  if (!(std::isfinite(threshold) && threshold >= 0.0)) {
    throw Error("append_face_patch", "threshold",
                "must be finite and non-negative, got " + std::to_string(threshold));
  }
  if (face.size() < 3) {
    throw Error("append_face_patch", "face", "needs 3 corners or more, got " + std::to_string(face.size()));
  }
  scratch.corners.clear();
  if (tree.empty()) return 0;
  Aabb box;
  for (const Vec3& p : face) box.extend(p);
  const double size = box.size().norm();
  box = box.inflated(threshold);
  const double cos_max = std::cos(flush_face_angle);
  const auto nodes = tree.nodes();
  const auto triangles = tree.triangles();
  detail::TraversalStack<std::uint32_t> stack;
  stack.push(0);
  while (!stack.empty()) {
    const AabbTree::Node& node = nodes[stack.pop()];
    if (!node.box.overlaps(box)) continue;
    if (!node.is_leaf()) {
      stack.push(node.index + 1);
      stack.push(node.index);
      continue;
    }
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      const AabbTree::LeafTriangle& t = triangles[i];
      const Vec3& m = t.normal;
      if (-m.dot(outward) < cos_max || detail::triangle_misses_box(t, box)) continue;
      // The face on the triangle's plane, each corner with its gap above the plane.
      scratch.polygon.clear();
      for (const Vec3& p : face) {
        const double gap = (p - t.a).dot(m);
        scratch.polygon.push_back({p - gap * m, gap});
      }
      const auto clip = [&](const auto& value) {
        detail::clip_polygon(scratch.polygon, value, scratch.clipped);
        std::swap(scratch.polygon, scratch.clipped);
      };
      clip([&](const detail::PatchVertex& v) { return threshold - v.gap; });
      clip([&](const detail::PatchVertex& v) { return threshold + v.gap; });
      const std::array<const Vec3*, 3> corner{&t.a, &t.b, &t.c};
      for (std::size_t k = 0; k < 3; ++k) {
        const Vec3& from = *corner[k];
        const Vec3 inward = m.cross(*corner[(k + 1) % 3] - from).normalized();
        clip([&](const detail::PatchVertex& v) { return (v.point - from).dot(inward); });
      }
      if (scratch.polygon.empty()) continue;
      for (const detail::PatchVertex& v : scratch.polygon) {
        scratch.corners.push_back({v.point, v.point + v.gap * m, -m, v.gap, t.id});
      }
      scratch.triangles.push_back(t.id);
    }
  }
  if (scratch.corners.empty()) return 0;
  const Vec3 u = outward.unitOrthogonal(), v = outward.cross(u);
  const std::size_t before = out.size();
  detail::append_hull_corners(scratch.corners, u, v, 1e-9 * size, scratch.order, scratch.hull, out);
  return out.size() - before;
}

/// Replaces, among `contacts` (what `find_contacts` found for `shape` at `pose` on `tree`'s
/// mesh with the same `threshold`), the contacts of every triangle flush with a flat face of
/// the shape by the corners of that face's patch (`append_face_patch`), appended after the
/// contacts kept. A contact of another triangle that lies on the patch (its shape point within
/// the threshold of the face's plane, its object point within the threshold of the patch) is
/// part of it and goes too: a triangle whose edge meets the face, such as the next face of a
/// box the pad overhangs, would otherwise leave a stray point on the patch's rim. Only the
/// faces that some contact's normal points out of (within `flush_face_angle`) are examined,
/// so contacts with no flat face near are left as they are at the cost of one look-up each.
/// Uses `scratch`.
template <ConvexShape S>
void patch_flush_contacts(const AabbTree& tree, const S& shape, const Pose& pose,
                          double threshold, std::vector<MeshContact>& contacts,
                          ContactPatchScratch& scratch) {
  scratch.faces_done.clear();
  scratch.faces.clear();
  scratch.patch.clear();
  scratch.triangles.clear();
  const double cos_max = std::cos(flush_face_angle);
  const Mat3& r = pose.linear();
  for (const MeshContact& c : contacts) {
    Vec3 normal;
    const int f = detail::flush_face(shape, r.transpose() * c.normal, cos_max, scratch.local_face, normal);
    if (f < 0 || std::find(scratch.faces_done.begin(), scratch.faces_done.end(), f) != scratch.faces_done.end()) {
      continue;
    }
    scratch.faces_done.push_back(f);
    scratch.face.clear();
    for (const Vec3& p : scratch.local_face) scratch.face.push_back(pose * p);
    const Vec3 outward = r * normal;
    const std::size_t first = scratch.patch.size();
    if (append_face_patch(tree, scratch.face, outward, threshold, scratch, scratch.patch) > 0) {
      scratch.faces.push_back({scratch.face.front(), outward, first, scratch.patch.size()});
    }
  }
  if (scratch.patch.empty()) return;
  std::sort(scratch.triangles.begin(), scratch.triangles.end());
  const auto on_patch = [&](const MeshContact& c) {
    return std::any_of(scratch.faces.begin(), scratch.faces.end(), [&](const detail::FacePatch& f) {
      if (std::abs((c.shape_point - f.origin).dot(f.outward)) > threshold) return false;
      const Vec3 u = f.outward.unitOrthogonal(), v = f.outward.cross(u);
      const std::span<const MeshContact> ring(scratch.patch.data() + f.first, f.last - f.first);
      return detail::near_polygon(ring, u, v, c.object_point, threshold);
    });
  };
  std::erase_if(contacts, [&](const MeshContact& c) {
    return std::binary_search(scratch.triangles.begin(), scratch.triangles.end(), c.triangle) ||
           on_patch(c);
  });
  contacts.insert(contacts.end(), scratch.patch.begin(), scratch.patch.end());
}

/// `patch_flush_contacts` for whichever model `shape` holds.
inline void patch_flush_contacts(const AabbTree& tree, const AnyShape& shape, const Pose& pose,
                                 double threshold, std::vector<MeshContact>& contacts,
                                 ContactPatchScratch& scratch) {
  std::visit([&](const auto& s) { patch_flush_contacts(tree, s, pose, threshold, contacts, scratch); },
             shape);
}

}  // namespace graspdb
