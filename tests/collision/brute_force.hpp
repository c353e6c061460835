#pragma once
// Reference answers for the tree queries: the same per-triangle decisions applied to every
// triangle, no tree. The kernels themselves are checked against analytic and independent
// answers in gjk.cpp; comparing the tree against these checks its culling and ordering.
// Also the seeded random poses and shapes the collision tests share.

#include <algorithm>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "graspdb/collision/closest_point.hpp"
#include "graspdb/collision/contacts.hpp"
#include "graspdb/collision/distance.hpp"
#include "graspdb/collision/intersect.hpp"
#include "graspdb/collision/ray_cast.hpp"

namespace graspdb::reference {

template <ConvexShape S>
bool intersects(const AabbTree& tree, const S& shape, const Pose& pose, Narrowphase method) {
  const Aabb box = world_bounds(shape, pose);
  const detail::LocalFrame frame(pose);
  for (const AabbTree::LeafTriangle& t : tree.triangles()) {
    if (detail::triangle_misses_box(t, box)) continue;
    if (detail::shape_touches_triangle(shape, detail::triangle_to_local(frame, t), method))
      return true;
  }
  return false;
}

template <ConvexShape S>
std::vector<MeshContact> contacts(const AabbTree& tree, const S& shape, const Pose& pose,
                                  double threshold) {
  const detail::LocalFrame frame(pose);
  std::vector<MeshContact> out;
  for (const AabbTree::LeafTriangle& t : tree.triangles()) {
    detail::TriangleGap gap;
    if (t.normal.isZero(0.0)) continue;
    if (!detail::shape_triangle_gap(shape, detail::triangle_to_local(frame, t), threshold, gap))
      continue;
    out.push_back({pose * gap.object_point, pose * gap.shape_point, -t.normal, gap.gap, t.id});
  }
  return out;
}

/// The smallest gap over all triangles (any triangle attaining it).
template <ConvexShape S>
std::optional<MeshContact> distance(const AabbTree& tree, const S& shape, const Pose& pose,
                                    double max_distance) {
  const detail::LocalFrame frame(pose);
  std::optional<MeshContact> best;
  for (const AabbTree::LeafTriangle& t : tree.triangles()) {
    detail::TriangleGap gap;
    if (!detail::shape_triangle_gap(shape, detail::triangle_to_local(frame, t), max_distance,
                                    gap)) {
      continue;
    }
    if (!best || gap.gap < best->distance) {
      best = MeshContact{pose * gap.object_point, pose * gap.shape_point, -t.normal, gap.gap,
                         t.id};
    }
  }
  return best;
}

inline std::optional<SurfacePoint> closest_point(const AabbTree& tree, const Vec3& p) {
  std::optional<SurfacePoint> best;
  for (const AabbTree::LeafTriangle& t : tree.triangles()) {
    const Vec3 q = detail::closest_point_on_triangle(p, t.a, t.b, t.c);
    const double d = (q - p).norm();
    if (!best || d < best->distance) best = SurfacePoint{q, d, t.id};
  }
  return best;
}

inline std::optional<RayHit> ray_cast(const AabbTree& tree, const Vec3& origin,
                                      const Vec3& direction) {
  const Vec3 d = direction.normalized();
  const detail::ShearedRay ray(origin, d);
  std::optional<RayHit> best;
  for (const AabbTree::LeafTriangle& t : tree.triangles()) {
    const double s = detail::ray_triangle(ray, t, std::numeric_limits<double>::infinity());
    if (std::isfinite(s) && (!best || s < best->distance)) {
      best = RayHit{s, origin + s * d, t.normal, t.id};
    }
  }
  return best;
}

// --- seeded random inputs ---------------------------------------------------------------

inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 d;
  do d = Vec3(g(rng), g(rng), g(rng));
  while (d.norm() < 1e-3);
  return d.normalized();
}

inline Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

/// A uniformly rotated pose whose translation is uniform in `region`.
inline Pose random_pose(std::mt19937_64& rng, const Aabb& region) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Pose p = Pose::Identity();
  p.linear() = random_rotation(rng);
  for (int k = 0; k < 3; ++k) p.translation()[k] = region.lo[k] + u(rng) * region.size()[k];
  return p;
}

/// A 60-point random polytope of about `size` metres.
inline ConvexPolytope random_polytope(std::mt19937_64& rng, double size, double margin = 0.0) {
  std::vector<Vec3> points;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    points.emplace_back(size * u(rng), 0.6 * size * u(rng), 0.4 * size * u(rng));
  }
  return ConvexPolytope(points, margin);
}

/// One of each model, sized like finger links (1-3 cm), some with margins.
inline std::vector<AnyShape> link_like_shapes() {
  std::mt19937_64 rng(5);
  return {Sphere(0.012), Sphere(0.008, 0.002), Box(Vec3(0.01, 0.015, 0.025)),
          Box(Vec3(0.02, 0.005, 0.01), 0.003), Capsule(0.008, 0.02), Capsule(0.005, 0.015, 0.002),
          Cylinder(0.01, 0.02), Cylinder(0.012, 0.006, 0.002), random_polytope(rng, 0.02),
          random_polytope(rng, 0.015, 0.002)};
}

}  // namespace graspdb::reference
