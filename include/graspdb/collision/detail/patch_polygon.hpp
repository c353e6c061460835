#pragma once
/// \file
/// The polygon kernels of the contact patch: clipping a convex polygon by a half-plane
/// (Sutherland-Hodgman) and the corners of a point set's convex hull in a plane (Andrew's
/// monotone chain).

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "graspdb/collision/mesh_contact.hpp"
#include "graspdb/core/types.hpp"

namespace graspdb::detail {

/// A corner of a patch piece: a point on the object triangle's plane and the gap (m) from
/// there to the link's face, measured along the triangle's outward normal.
struct PatchVertex {
  Vec3 point;
  double gap;
};

/// Replaces `out` by the part of the convex polygon `in` where the affine function `value`
/// is non-negative; new corners are interpolated, gaps with them. `in` and `out` must differ.
template <class Value>
void clip_polygon(std::span<const PatchVertex> in, const Value& value,
                  std::vector<PatchVertex>& out) {
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const PatchVertex& a = in[i];
    const PatchVertex& b = in[(i + 1) % n];
    const double va = value(a), vb = value(b);
    if (va >= 0.0) out.push_back(a);
    if ((va >= 0.0) != (vb >= 0.0)) {
      const double t = va / (va - vb);
      out.push_back({a.point + t * (b.point - a.point), a.gap + t * (b.gap - a.gap)});
    }
  }
}

/// Appends to `out` the contacts of `points` at the corners of the convex hull of their
/// object points projected on the plane spanned by the unit vectors `u`, `v`, counter-
/// clockwise. Points within `tolerance` (m) of one kept before are dropped first (a corner
/// shared by two pieces comes twice, up to rounding, and near-duplicates would spoil the
/// turn tests), then points within `tolerance` of the line through their hull neighbours.
inline void append_hull_corners(std::span<const MeshContact> points, const Vec3& u, const Vec3& v,
                                double tolerance, std::vector<std::size_t>& order,
                                std::vector<std::size_t>& hull, std::vector<MeshContact>& out) {
  const auto uv = [&](std::size_t i) {
    return Eigen::Vector2d(points[i].object_point.dot(u), points[i].object_point.dot(v));
  };
  order.resize(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto pa = uv(a), pb = uv(b);
    return pa.x() < pb.x() || (pa.x() == pb.x() && pa.y() < pb.y());
  });
  // Drop near-duplicates: in u order, only the kept points less than `tolerance` behind in u
  // can be that close.
  std::size_t n = 0;
  for (const std::size_t i : order) {
    const auto p = uv(i);
    bool duplicate = false;
    for (std::size_t k = n; k-- > 0 && uv(order[k]).x() >= p.x() - tolerance;) {
      if ((uv(order[k]) - p).norm() <= tolerance) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) order[n++] = i;
  }
  order.resize(n);
  if (n == 0) return;
  const auto turns_left = [&](std::size_t o, std::size_t a, std::size_t b) {
    const auto po = uv(o), pa = uv(a), pb = uv(b);
    const double cross = (pa.x() - po.x()) * (pb.y() - po.y()) - (pa.y() - po.y()) * (pb.x() - po.x());
    return cross > tolerance * (pb - po).norm();
  };
  hull.clear();
  for (std::size_t k = 0; k < n; ++k) {
    while (hull.size() >= 2 && !turns_left(hull[hull.size() - 2], hull.back(), order[k])) hull.pop_back();
    hull.push_back(order[k]);
  }
  const std::size_t lower = hull.size() + 1;
  for (std::size_t k = n - 1; k-- > 0;) {
    while (hull.size() >= lower && !turns_left(hull[hull.size() - 2], hull.back(), order[k])) hull.pop_back();
    hull.push_back(order[k]);
  }
  if (hull.size() > 1) hull.pop_back();
  for (const std::size_t i : hull) out.push_back(points[i]);
}

/// True when `p` projected on the plane of `u`, `v` is within `tolerance` (m) of the polygon
/// of the object points of `ring` (the counter-clockwise corners `append_hull_corners` gave
/// for the same `u`, `v`; one corner is a point, two a segment).
inline bool near_polygon(std::span<const MeshContact> ring, const Vec3& u, const Vec3& v,
                         const Vec3& p, double tolerance) noexcept {
  const auto uv = [&](const Vec3& x) { return Eigen::Vector2d(x.dot(u), x.dot(v)); };
  const Eigen::Vector2d q = uv(p);
  if (ring.size() <= 2) {
    const Eigen::Vector2d a = uv(ring.front().object_point), b = uv(ring.back().object_point);
    const Eigen::Vector2d e = b - a;
    const double length2 = e.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((q - a).dot(e) / length2, 0.0, 1.0) : 0.0;
    return (a + t * e - q).norm() <= tolerance;
  }
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d a = uv(ring[i].object_point);
    const Eigen::Vector2d e = uv(ring[(i + 1) % ring.size()].object_point) - a;
    if (e.x() * (q - a).y() - e.y() * (q - a).x() < -tolerance * e.norm()) return false;
  }
  return true;
}

}  // namespace graspdb::detail
