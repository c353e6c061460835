#pragma once
/// \file
/// The first triangle a ray meets (watertight: a ray through a shared edge or corner hits),
/// both faces counting, children visited nearest entry first and pruned by the best hit so
/// far. Safe from many threads; never allocates.

#include <algorithm>
#include <utility>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "graspdb/collision/detail/traversal.hpp"
#include "graspdb/geometry/aabb_tree.hpp"

namespace graspdb {

/// Where a ray first meets a mesh (object frame, metres).
struct RayHit {
  /// Distance from the ray's origin along its unit direction.
  double distance = 0.0;
  Vec3 point = Vec3::Zero();
  /// The unit outward normal of the triangle hit (whichever side the ray came from).
  Vec3 outward_normal = Vec3::Zero();
  /// The triangle hit (index in the source mesh).
  std::uint32_t triangle = 0;
};

namespace detail {

/// Entry distance of the ray into `box`, or +inf when it misses it within [0, limit].
/// An axis the ray runs parallel to (infinite inverse) only asks whether the origin lies
/// within the slab.
inline double ray_box_entry(const Vec3& origin, const Vec3& inverse, const Aabb& box,
                            double limit) noexcept {
  constexpr double miss = std::numeric_limits<double>::infinity();
  double enter = 0.0, leave = limit;
  for (int k = 0; k < 3; ++k) {
    if (std::isinf(inverse[k])) {
      if (origin[k] < box.lo[k] || origin[k] > box.hi[k]) return miss;
      continue;
    }
    const double t1 = (box.lo[k] - origin[k]) * inverse[k];
    const double t2 = (box.hi[k] - origin[k]) * inverse[k];
    enter = std::max(enter, std::min(t1, t2));
    leave = std::min(leave, std::max(t1, t2));
  }
  return enter <= leave ? enter : miss;
}

/// A ray prepared for the watertight test: the axis of the direction's largest component
/// becomes z, and the shear that maps the direction onto +z.
struct ShearedRay {
  Vec3 origin;
  int kx, ky, kz;
  double sx, sy, sz;

  ShearedRay(const Vec3& o, const Vec3& d) noexcept : origin(o) {
    d.cwiseAbs().maxCoeff(&kz);
    kx = (kz + 1) % 3;
    ky = (kx + 1) % 3;
    if (d[kz] < 0.0) std::swap(kx, ky);
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
    sz = 1.0 / d[kz];
  }
};

/// Distance along the unit ray to triangle `t`, or +inf when missed or beyond `limit`
/// (watertight test of Woop, Benthin and Wald, JCGT 2013: corners are sheared into the
/// ray's frame one by one, so two triangles sharing an edge or corner evaluate it with
/// identical arithmetic and a ray cannot slip between them). Zero-area triangles are never
/// hit.
inline double ray_triangle(const ShearedRay& ray, const AabbTree::LeafTriangle& t,
                           double limit) noexcept {
  constexpr double miss = std::numeric_limits<double>::infinity();
  if (t.normal.isZero(0.0)) return miss;
  const Vec3 a = t.a - ray.origin, b = t.b - ray.origin, c = t.c - ray.origin;
  const double ax = a[ray.kx] - ray.sx * a[ray.kz], ay = a[ray.ky] - ray.sy * a[ray.kz];
  const double bx = b[ray.kx] - ray.sx * b[ray.kz], by = b[ray.ky] - ray.sy * b[ray.kz];
  const double cx = c[ray.kx] - ray.sx * c[ray.kz], cy = c[ray.ky] - ray.sy * c[ray.kz];
  const double u = cx * by - cy * bx;
  const double v = ax * cy - ay * cx;
  const double w = bx * ay - by * ax;
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return miss;
  const double det = u + v + w;
  if (det == 0.0) return miss;
  const double depth =
      (u * a[ray.kz] + v * b[ray.kz] + w * c[ray.kz]) * ray.sz / det;
  return depth >= 0.0 && depth <= limit ? depth : miss;
}

}  // namespace detail

/// The first hit of the ray from `origin` along `direction` (any non-zero length; it is
/// normalised) within `max_distance` metres; nullopt when nothing is hit, the mesh is empty
/// or the direction is zero or not finite.
inline std::optional<RayHit> ray_cast(
    const AabbTree& tree, const Vec3& origin, const Vec3& direction,
    double max_distance = std::numeric_limits<double>::infinity()) noexcept {
  const double length = direction.norm();
  if (tree.empty() || !(length > 0.0) || !std::isfinite(length)) return std::nullopt;
  const Vec3 d = direction / length;
  const Vec3 inverse = d.cwiseInverse();
  const detail::ShearedRay ray(origin, d);
  const auto nodes = tree.nodes();
  const auto triangles = tree.triangles();
  double best = max_distance;
  const AabbTree::LeafTriangle* hit = nullptr;
  struct Pending {
    std::uint32_t node;
    double entry;
  };
  detail::TraversalStack<Pending> stack;
  // Entries are +inf for boxes the ray misses: only finite ones within the best are kept.
  const auto worth = [&](double entry) { return entry <= best && std::isfinite(entry); };
  const double root = detail::ray_box_entry(origin, inverse, nodes[0].box, best);
  if (worth(root)) stack.push({0, root});
  while (!stack.empty()) {
    const Pending pending = stack.pop();
    if (pending.entry > best) continue;
    const AabbTree::Node& node = nodes[pending.node];
    if (!node.is_leaf()) {
      const Pending first{node.index,
                          detail::ray_box_entry(origin, inverse, nodes[node.index].box, best)};
      const Pending second{
          node.index + 1, detail::ray_box_entry(origin, inverse, nodes[node.index + 1].box, best)};
      const bool first_nearer = first.entry <= second.entry;
      const Pending& near = first_nearer ? first : second;
      const Pending& far = first_nearer ? second : first;
      if (worth(far.entry)) stack.push(far);
      if (worth(near.entry)) stack.push(near);
      continue;
    }
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      const double t = detail::ray_triangle(ray, triangles[i], best);
      if (t < best || (hit == nullptr && t <= best && std::isfinite(t))) {
        best = t;
        hit = &triangles[i];
      }
    }
  }
  if (hit == nullptr) return std::nullopt;
  return RayHit{best, origin + best * d, hit->normal, hit->id};
}

}  // namespace graspdb
