#pragma once
/// \file
/// Convex shapes described by their support functions, the currency of GJK and MPR: hand
/// links (palm pieces, finger links) are modelled by them. Every shape lives in its own local
/// frame (metres) and may be inflated by a margin, i.e. replaced by its Minkowski sum with a
/// ball of that radius.
///
/// Each model is a "rounded core": the shape equals `core ⊕ ball(rounding())`. A sphere is a
/// point core rounded by radius + margin, a capsule a segment core, the others their own core
/// rounded by the margin. Distance queries run GJK on the cores and subtract the rounding,
/// which makes them exact for spheres and capsules and fast for all.
///
/// Shapes of different types are kept together as `AnyShape`, a `std::variant`: the set of
/// models is closed, a variant stores them by value in one contiguous array, and a query
/// dispatches once per shape (with `std::visit`) into code compiled for that concrete type,
/// never once per support call.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/aabb.hpp"
#include "graspdb/geometry/detail/convex_hull.hpp"

namespace graspdb {

/// A convex set given by its support function. Required, all in the local frame:
/// `support(d)`: a farthest point along direction `d` (any non-zero length; margin included);
/// `local_bounds()`: an Aabb containing the shape; `bounding_radius()`: the radius of a ball
/// about the local origin containing the shape; `margin()`: the inflation in metres.
/// Optional, used when present: `core_support(d)` with `rounding()` (the shape is the core
/// grown by `rounding()`), `core_support(d, hint)` (a warm-started support, `hint` a vertex
/// index the shape may read and update), `center()` (a point inside the shape).
template <class S>
concept ConvexShape = requires(const S& s, const Vec3& d) {
  { s.support(d) } -> std::convertible_to<Vec3>;
  { s.local_bounds() } -> std::convertible_to<Aabb>;
  { s.bounding_radius() } -> std::convertible_to<double>;
  { s.margin() } -> std::convertible_to<double>;
};

namespace detail {

inline double shape_checked_length(const char* shape, const char* parameter, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw Error(shape, parameter,
                "must be finite and non-negative, got " + std::to_string(value));
  }
  return value;
}

/// `d / |d|`, or zero for a zero direction.
inline Vec3 shape_unit(const Vec3& d) noexcept {
  const double n = d.norm();
  return n > 0.0 ? Vec3(d / n) : Vec3::Zero();
}

}  // namespace detail

/// A ball of `radius` about the local origin, grown by `margin`.
class Sphere {
 public:
  explicit Sphere(double radius, double margin = 0.0)
      : radius_(detail::shape_checked_length("Sphere", "radius", radius)),
        margin_(detail::shape_checked_length("Sphere", "margin", margin)) {}

  double radius() const noexcept { return radius_; }
  double margin() const noexcept { return margin_; }
  double rounding() const noexcept { return radius_ + margin_; }
  Vec3 core_support(const Vec3&) const noexcept { return Vec3::Zero(); }
  Vec3 support(const Vec3& d) const noexcept { return rounding() * detail::shape_unit(d); }
  Vec3 center() const noexcept { return Vec3::Zero(); }
  Aabb local_bounds() const noexcept {
    return {Vec3::Constant(-rounding()), Vec3::Constant(rounding())};
  }
  double bounding_radius() const noexcept { return rounding(); }

 private:
  double radius_;
  double margin_;
};

/// The box [-h, h] (h = `half_extents`, metres per axis) about the local origin, grown by
/// `margin` (which rounds its edges and corners).
class Box {
 public:
  explicit Box(const Vec3& half_extents, double margin = 0.0)
      : half_(detail::shape_checked_length("Box", "half_extents.x", half_extents.x()),
              detail::shape_checked_length("Box", "half_extents.y", half_extents.y()),
              detail::shape_checked_length("Box", "half_extents.z", half_extents.z())),
        margin_(detail::shape_checked_length("Box", "margin", margin)) {}

  const Vec3& half_extents() const noexcept { return half_; }
  double margin() const noexcept { return margin_; }
  double rounding() const noexcept { return margin_; }
  Vec3 core_support(const Vec3& d) const noexcept {
    return {d.x() < 0.0 ? -half_.x() : half_.x(), d.y() < 0.0 ? -half_.y() : half_.y(),
            d.z() < 0.0 ? -half_.z() : half_.z()};
  }
  Vec3 support(const Vec3& d) const noexcept {
    return core_support(d) + margin_ * detail::shape_unit(d);
  }
  Vec3 center() const noexcept { return Vec3::Zero(); }
  Aabb local_bounds() const noexcept {
    const Vec3 e = half_ + Vec3::Constant(margin_);
    return {-e, e};
  }
  double bounding_radius() const noexcept { return half_.norm() + margin_; }

 private:
  Vec3 half_;
  double margin_;
};

/// The points within `radius` of the segment z in [-half_length, half_length] on the local
/// z axis, grown by `margin`.
class Capsule {
 public:
  Capsule(double radius, double half_length, double margin = 0.0)
      : radius_(detail::shape_checked_length("Capsule", "radius", radius)),
        half_length_(detail::shape_checked_length("Capsule", "half_length", half_length)),
        margin_(detail::shape_checked_length("Capsule", "margin", margin)) {}

  double radius() const noexcept { return radius_; }
  double half_length() const noexcept { return half_length_; }
  double margin() const noexcept { return margin_; }
  double rounding() const noexcept { return radius_ + margin_; }
  Vec3 core_support(const Vec3& d) const noexcept {
    return {0.0, 0.0, d.z() < 0.0 ? -half_length_ : half_length_};
  }
  Vec3 support(const Vec3& d) const noexcept {
    return core_support(d) + rounding() * detail::shape_unit(d);
  }
  Vec3 center() const noexcept { return Vec3::Zero(); }
  Aabb local_bounds() const noexcept {
    const Vec3 e(rounding(), rounding(), half_length_ + rounding());
    return {-e, e};
  }
  double bounding_radius() const noexcept { return half_length_ + rounding(); }

 private:
  double radius_;
  double half_length_;
  double margin_;
};

/// The solid cylinder of `radius` about the local z axis spanning z in [-half_height,
/// half_height], grown by `margin`.
class Cylinder {
 public:
  Cylinder(double radius, double half_height, double margin = 0.0)
      : radius_(detail::shape_checked_length("Cylinder", "radius", radius)),
        half_height_(detail::shape_checked_length("Cylinder", "half_height", half_height)),
        margin_(detail::shape_checked_length("Cylinder", "margin", margin)) {}

  double radius() const noexcept { return radius_; }
  double half_height() const noexcept { return half_height_; }
  double margin() const noexcept { return margin_; }
  double rounding() const noexcept { return margin_; }
  Vec3 core_support(const Vec3& d) const noexcept {
    const double planar = std::hypot(d.x(), d.y());
    const double z = d.z() < 0.0 ? -half_height_ : half_height_;
    if (!(planar > 0.0)) return {0.0, 0.0, z};
    return {radius_ * d.x() / planar, radius_ * d.y() / planar, z};
  }
  Vec3 support(const Vec3& d) const noexcept {
    return core_support(d) + margin_ * detail::shape_unit(d);
  }
  Vec3 center() const noexcept { return Vec3::Zero(); }
  Aabb local_bounds() const noexcept {
    const Vec3 e(radius_ + margin_, radius_ + margin_, half_height_ + margin_);
    return {-e, e};
  }
  double bounding_radius() const noexcept { return std::hypot(radius_, half_height_) + margin_; }

 private:
  double radius_;
  double half_height_;
  double margin_;
};

/// The convex hull of a point set (a link's vertices, in its local frame), grown by `margin`.
/// Construction keeps only the hull's vertices and their edge graph, so a support query
/// climbs from a good start vertex (the extreme of the direction's dominant axis, or the
/// caller's warm-start hint) to the farthest vertex, visiting O(sqrt n) vertices; for small
/// hulls and flat sets a plain scan is faster and is used instead. Points closer than 1e-10
/// of the coordinate scale to the hull's surface may be dropped, which changes support
/// values by no more than that.
class ConvexPolytope {
 public:
  /// Throws `Error` when `points` is empty, holds a non-finite coordinate or the margin is
  /// negative.
  explicit ConvexPolytope(std::span<const Vec3> points, double margin = 0.0)
      : margin_(detail::shape_checked_length("ConvexPolytope", "margin", margin)) {
    if (points.empty()) throw Error("ConvexPolytope", "points", "needs at least one point");
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!points[i].allFinite()) {
        throw Error("ConvexPolytope", "point " + std::to_string(i),
                    "coordinate is NaN or infinite");
      }
    }
    build(points);
  }

  /// The hull's vertices (all input points when the set is flat).
  std::span<const Vec3> vertices() const noexcept { return vertices_; }
  /// The hull's flat faces (none when the set is flat): face f's outward unit normal, and its
  /// corners as indices into `vertices()`, counter-clockwise seen from outside.
  std::size_t face_count() const noexcept { return faces_.normals.size(); }
  const Vec3& face_normal(std::size_t f) const noexcept { return faces_.normals[f]; }
  std::span<const std::uint32_t> face_corners(std::size_t f) const noexcept {
    return std::span<const std::uint32_t>(faces_.corners)
        .subspan(faces_.starts[f], faces_.starts[f + 1] - faces_.starts[f]);
  }
  /// True when support queries climb the hull graph rather than scanning.
  bool climbs() const noexcept { return !offsets_.empty(); }
  double margin() const noexcept { return margin_; }
  double rounding() const noexcept { return margin_; }

  /// The farthest vertex along `d`, starting the climb from vertex `hint` (any value; a stale
  /// or out-of-range hint only costs time) and leaving the answer's index in it.
  Vec3 core_support(const Vec3& d, std::uint32_t& hint) const noexcept {
    if (!climbs()) {
      std::uint32_t best = 0;
      double value = vertices_[0].dot(d);
      for (std::uint32_t i = 1; i < vertices_.size(); ++i) {
        const double v = vertices_[i].dot(d);
        if (v > value) value = v, best = i;
      }
      hint = best;
      return vertices_[best];
    }
    std::uint32_t at = hint < vertices_.size() ? hint : start_for(d);
    double value = vertices_[at].dot(d);
    for (bool moved = true; moved;) {
      moved = false;
      for (std::uint32_t k = offsets_[at]; k < offsets_[at + 1]; ++k) {
        const std::uint32_t next = neighbours_[k];
        const double v = vertices_[next].dot(d);
        if (v > value) {
          value = v;
          at = next;
          moved = true;
          break;
        }
      }
    }
    hint = at;
    return vertices_[at];
  }
  Vec3 core_support(const Vec3& d) const noexcept {
    std::uint32_t hint = start_for(d);
    return core_support(d, hint);
  }
  Vec3 support(const Vec3& d) const noexcept {
    return core_support(d) + margin_ * detail::shape_unit(d);
  }
  /// The vertex centroid: inside the hull.
  Vec3 center() const noexcept { return center_; }
  Aabb local_bounds() const noexcept { return bounds_.inflated(margin_); }
  double bounding_radius() const noexcept { return radius_ + margin_; }

 private:
  /// Hulls up to this many vertices are scanned: a scan beats a climb there.
  static constexpr std::size_t scan_limit = 24;

  std::uint32_t start_for(const Vec3& d) const noexcept {
    int axis = 0;
    d.cwiseAbs().maxCoeff(&axis);
    return axis_start_[static_cast<std::size_t>(2 * axis + (d[axis] > 0.0 ? 1 : 0))];
  }

  void build(std::span<const Vec3> points) {
    if (points.size() > scan_limit) {
      if (auto graph = detail::hull_graph(points)) {
        for (std::uint32_t v : graph->vertices) vertices_.push_back(points[v]);
        if (vertices_.size() > scan_limit) {
          offsets_ = std::move(graph->offsets);
          neighbours_ = std::move(graph->neighbours);
        }
        summarise();
        if (!matches_scan(points)) vertices_.clear();
      }
    }
    if (vertices_.empty()) {
      offsets_.clear();
      neighbours_.clear();
      vertices_.assign(points.begin(), points.end());
      summarise();
    }
    faces_ = detail::hull_polygons(vertices_);
  }

  void summarise() noexcept {
    bounds_ = Aabb{};
    center_ = Vec3::Zero();
    radius_ = 0.0;
    for (const Vec3& v : vertices_) {
      bounds_.extend(v);
      center_ += v;
      radius_ = std::max(radius_, v.norm());
    }
    center_ /= static_cast<double>(vertices_.size());
    for (std::size_t k = 0; k < 6; ++k) {
      const int axis = static_cast<int>(k / 2);
      const double sign = (k % 2 == 1) ? 1.0 : -1.0;
      std::uint32_t best = 0;
      for (std::uint32_t i = 1; i < vertices_.size(); ++i) {
        if (sign * vertices_[i][axis] > sign * vertices_[best][axis]) best = i;
      }
      axis_start_[k] = best;
    }
  }

  /// Guards against a hull spoiled by rounding: along a fixed spread of directions the
  /// support must reach every input point's value.
  bool matches_scan(std::span<const Vec3> points) const noexcept {
    const double tolerance = 1e-9 * std::max(radius_, bounds_.size().maxCoeff());
    constexpr int count = 64;
    for (int i = 0; i < count; ++i) {
      // Fibonacci sphere: well-spread directions without randomness.
      const double z = 1.0 - (2.0 * i + 1.0) / count;
      const double phi = 2.399963229728653 * i;
      const double r = std::sqrt(1.0 - z * z);
      const Vec3 d(r * std::cos(phi), r * std::sin(phi), z);
      double scan = points[0].dot(d);
      for (const Vec3& v : points) scan = std::max(scan, v.dot(d));
      if (core_support(d).dot(d) < scan - tolerance) return false;
    }
    return true;
  }

  std::vector<Vec3> vertices_;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> neighbours_;
  detail::HullPolygons faces_;
  std::array<std::uint32_t, 6> axis_start_{};
  Aabb bounds_;
  Vec3 center_ = Vec3::Zero();
  double radius_ = 0.0;
  double margin_;
};

namespace detail {

template <class S>
concept ShapeHasCore = requires(const S& s, const Vec3& d) {
  { s.core_support(d) } -> std::convertible_to<Vec3>;
  { s.rounding() } -> std::convertible_to<double>;
};

template <class S>
concept ShapeHasHintedCore = ShapeHasCore<S> && requires(const S& s, const Vec3& d,
                                                         std::uint32_t& hint) {
  { s.core_support(d, hint) } -> std::convertible_to<Vec3>;
};

template <class S>
concept ShapeHasCenter = requires(const S& s) {
  { s.center() } -> std::convertible_to<Vec3>;
};

/// The core's support (the whole shape's when it declares no core).
template <ConvexShape S>
Vec3 shape_core_support(const S& s, const Vec3& d, std::uint32_t& hint) noexcept {
  if constexpr (ShapeHasHintedCore<S>) {
    return s.core_support(d, hint);
  } else if constexpr (ShapeHasCore<S>) {
    return s.core_support(d);
  } else {
    return s.support(d);
  }
}

/// The radius the core is grown by (0 when it declares no core).
template <ConvexShape S>
double shape_rounding(const S& s) noexcept {
  if constexpr (ShapeHasCore<S>) {
    return s.rounding();
  } else {
    return 0.0;
  }
}

/// A point inside the shape: its `center()`, else the mean of its six axis extremes.
template <ConvexShape S>
Vec3 shape_center(const S& s) noexcept {
  if constexpr (ShapeHasCenter<S>) {
    return s.center();
  } else {
    Vec3 sum = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      sum += s.support(Vec3::Unit(k)) + s.support(-Vec3::Unit(k));
    }
    return sum / 6.0;
  }
}

}  // namespace detail

/// The tight axis-aligned box, in the parent frame, of `shape` placed at `pose`: six support
/// queries along the parent's axes.
template <ConvexShape S>
Aabb world_bounds(const S& shape, const Pose& pose) noexcept {
  const Mat3& r = pose.linear();
  const double grow = detail::shape_rounding(shape);
  std::uint32_t hint = ~std::uint32_t{0};
  Aabb box;
  for (int k = 0; k < 3; ++k) {
    const Vec3 axis = r.row(k).transpose();
    box.hi[k] = r.row(k).dot(detail::shape_core_support(shape, axis, hint)) + grow;
    box.lo[k] = r.row(k).dot(detail::shape_core_support(shape, -axis, hint)) - grow;
  }
  box.lo += pose.translation();
  box.hi += pose.translation();
  return box;
}

/// Any of the toolkit's shape models, held by value (see the file comment for why a variant).
using AnyShape = std::variant<Sphere, Box, Capsule, Cylinder, ConvexPolytope>;

/// `world_bounds` of whichever model `shape` holds.
inline Aabb world_bounds(const AnyShape& shape, const Pose& pose) noexcept {
  return std::visit([&](const auto& s) { return world_bounds(s, pose); }, shape);
}

}  // namespace graspdb
