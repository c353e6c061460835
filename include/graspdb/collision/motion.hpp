#pragma once
/// \file
/// Motion queries for a set of convex shapes moving as one (a hand approaching, a finger
/// closing): how far can it go along a path before touching the mesh, and how far back
/// along a path must it go to come free.
///
/// A path is either a straight line (a start pose and a translation, parameter t in [0, 1])
/// or a callable: `path(t)` gives the set frame's pose (object frame) at t in [0, 1], or
/// `path(t, i)` the pose of the frame shape i's offset is expressed in (for shapes that move
/// differently, e.g. the links of a closing finger).
///
/// Approach uses conservative advancement (Mirtich's method): with every shape at least
/// its gap g from the mesh (shape_distance), the set may move on until some point of
/// some shape has moved g - tolerance / 2, which it cannot do without touching. Far from
/// the mesh that is one or two distance queries, where bisection would need dozens of
/// intersection tests, and it never steps through a thin wall. The motion of a shape
/// between two poses is bounded by |dx| + 2 sin(theta / 2) r (translation of its origin,
/// relative rotation angle theta, r its bounding radius); that bound is exact for
/// translations and holds for rotations about a fixed axis up to half a turn per step and
/// screw motions. Should a stranger path make the set overlap after a step anyway, the step
/// is bisected back with intersection tests.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "graspdb/collision/distance.hpp"
#include "graspdb/collision/shape_set.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/geometry/aabb_tree.hpp"

namespace graspdb {

/// Tolerances of the motion queries (metres of motion of the shapes' points).
struct MotionOptions {
  /// Approach stops with every shape free and the nearest at most this far from the mesh
  /// (contact found to within this); back-off's free parameter is within this much motion
  /// of a colliding one.
  double tolerance = 1e-4;
  /// Back-off probes the path every this many metres of motion before bisecting; a free
  /// stretch shorter than this may be stepped over.
  double back_off_step = 1e-3;
  /// Cap on advancement steps (one distance query per shape each).
  int max_steps = 100000;
};

/// The outcome of a motion query.
struct MotionResult {
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  /// The path parameter reached, in [0, 1].
  double t = 0.0;
  /// Approach: stopped because a shape came within tolerance of (or started in) contact.
  /// Back-off: the set still touches the mesh at t (it never came free on the path).
  bool contact = false;
  /// Approach: the shape that touched. Back-off: the last shape to come free (or the one
  /// still touching). `none` when no shape was involved.
  std::size_t shape = none;
};

/// A path giving the whole set's frame: `path(t)`.
template <class P>
concept SetPath = std::is_invocable_r_v<Pose, P&, double>;

/// A path giving each shape's frame: `path(t, i)`.
template <class P>
concept ShapePath = std::is_invocable_r_v<Pose, P&, double, std::size_t>;

namespace detail {

/// Largest displacement of a point within `radius` of a frame's origin when the frame goes
/// from pose a to pose b: |dx| + |Rb - Ra| r, where |Rb - Ra| = 2 sin(theta / 2) =
/// sqrt(3 - trace(Rb Ra^T)).
inline double motion_bound(const Pose& a, const Pose& b, double radius) noexcept {
  const double trace = b.linear().cwiseProduct(a.linear()).sum();
  return (b.translation() - a.translation()).norm() +
         std::sqrt(std::max(0.0, 3.0 - trace)) * radius;
}

inline void check_motion_options(const MotionOptions& options) {
  if (!(std::isfinite(options.tolerance) && options.tolerance > 0.0)) {
    throw Error("MotionOptions", "tolerance",
                "must be positive and finite, got " + std::to_string(options.tolerance));
  }
  if (!(std::isfinite(options.back_off_step) && options.back_off_step > 0.0)) {
    throw Error("MotionOptions", "back_off_step",
                "must be positive and finite, got " + std::to_string(options.back_off_step));
  }
}

/// Shapes, their poses along a path, and the motion bounds the queries step by.
/// `speed >= 0` marks a straight line moving every point `speed` metres per unit t.
template <class PoseOf>
class MotionModel {
 public:
  MotionModel(std::span<const PlacedShape> shapes, PoseOf pose_of, double speed)
      : shapes_(shapes), pose_of_(std::move(pose_of)), speed_(speed), radius_(shapes.size()) {
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      radius_[i] = std::visit([](const auto& s) { return s.bounding_radius(); }, shapes[i].shape);
    }
  }

  std::size_t size() const noexcept { return shapes_.size(); }
  const AnyShape& shape(std::size_t i) const noexcept { return shapes_[i].shape; }
  Pose pose(double t, std::size_t i) { return pose_of_(t, i) * shapes_[i].offset; }

  /// Motion of shape i's points from t0 to t1.
  double bound(double t0, double t1, std::size_t i) {
    if (speed_ >= 0.0) return std::abs(t1 - t0) * speed_;
    return motion_bound(pose(t0, i), pose(t1, i), radius_[i]);
  }
  double max_bound(double t0, double t1) {
    double m = 0.0;
    for (std::size_t i = 0; i < size(); ++i) m = std::max(m, bound(t0, t1, i));
    return m;
  }

  /// An estimate of shape i's motion over [t, 1], for capping distance queries: exact on a
  /// line, else summed over 64 knots.
  double remaining(double t, std::size_t i) {
    if (speed_ >= 0.0) return (1.0 - t) * speed_;
    if (knots_.empty()) tabulate();
    const auto k = std::min<std::size_t>(knot_count - 1, static_cast<std::size_t>(t * knot_count));
    return bound(t, static_cast<double>(k + 1) / knot_count, i) +
           knots_[i * (knot_count + 1) + k + 1];
  }

  /// The shape touching the mesh at t (trying `first` first), or MotionResult::none.
  std::size_t colliding(const AabbTree& tree, double t, std::size_t first) {
    if (first < size() && intersects(tree, shape(first), pose(t, first))) return first;
    for (std::size_t i = 0; i < size(); ++i) {
      if (i != first && intersects(tree, shape(i), pose(t, i))) return i;
    }
    return MotionResult::none;
  }

  /// The largest step from t with every shape moving at most allowed(i), halving from
  /// `guess`; 0 when none (within 2^-60).
  template <class Allowed>
  double step(double t, double guess, Allowed&& allowed) {
    double dt = std::min(guess, 1.0 - t);
    for (int halving = 0; halving < 60; ++halving, dt *= 0.5) {
      bool fits = true;
      for (std::size_t i = 0; i < size() && fits; ++i) fits = bound(t, t + dt, i) <= allowed(i);
      if (fits) return dt;
    }
    return 0.0;
  }

  bool straight() const noexcept { return speed_ >= 0.0; }
  double speed() const noexcept { return speed_; }

 private:
  static constexpr std::size_t knot_count = 64;

  void tabulate() {
    knots_.assign(size() * (knot_count + 1), 0.0);
    for (std::size_t i = 0; i < size(); ++i) {
      for (std::size_t k = knot_count; k-- > 0;) {
        knots_[i * (knot_count + 1) + k] =
            knots_[i * (knot_count + 1) + k + 1] +
            bound(static_cast<double>(k) / knot_count, static_cast<double>(k + 1) / knot_count, i);
      }
    }
  }

  std::span<const PlacedShape> shapes_;
  PoseOf pose_of_;
  double speed_;
  std::vector<double> radius_;
  std::vector<double> knots_;
};

template <class PoseOf>
MotionModel(std::span<const PlacedShape>, PoseOf, double) -> MotionModel<PoseOf>;

/// Bisects [free_t, hit_t] down to the tolerance; the answer is free.
template <class Model>
MotionResult bisect_contact(const AabbTree& tree, Model& model, double free_t, double hit_t,
                            std::size_t hit, double tolerance) {
  while (model.max_bound(free_t, hit_t) > tolerance && hit_t - free_t > 1e-15) {
    const double mid = 0.5 * (free_t + hit_t);
    const std::size_t c = model.colliding(tree, mid, hit);
    if (c == MotionResult::none) {
      free_t = mid;
    } else {
      hit_t = mid;
      hit = c;
    }
  }
  return {free_t, true, hit};
}

template <class Model>
MotionResult approach_engine(const AabbTree& tree, Model& model, const MotionOptions& options) {
  check_motion_options(options);
  const std::size_t n = model.size();
  if (n == 0 || tree.empty()) return {1.0, false, MotionResult::none};
  const double tol = options.tolerance;
  std::vector<double> gap(n, std::numeric_limits<double>::infinity());
  std::vector<char> reachable(n, 1);
  double t = 0.0, previous_t = 0.0, previous_dt = 1.0;
  for (int iteration = 0; iteration < options.max_steps; ++iteration) {
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t which = MotionResult::none;
    for (std::size_t i = 0; i < n; ++i) {
      if (!reachable[i]) continue;
      const Pose pose = model.pose(t, i);
      const double cap = model.remaining(t, i) + tol;
      const auto found = std::visit(
          [&](const auto& s) { return nearest_triangle(tree, s, pose, cap, 0.5 * tol); },
          model.shape(i));
      if (!found) {
        reachable[i] = 0;
        gap[i] = std::numeric_limits<double>::infinity();
        continue;
      }
      gap[i] = found->distance;
      if (gap[i] < nearest) nearest = gap[i], which = i;
    }
    if (which == MotionResult::none) return {1.0, false, MotionResult::none};
    if (nearest <= tol) {
      if (nearest > 0.0 || t == 0.0) return {t, true, which};
      return bisect_contact(tree, model, previous_t, t, which, tol);
    }
    if (t >= 1.0) return {1.0, false, MotionResult::none};
    double dt = 0.0;
    if (model.straight()) {
      dt = model.speed() > 0.0 ? (nearest - 0.5 * tol) / model.speed() : 1.0;
      dt = std::min(dt, 1.0 - t);
    } else {
      dt = model.step(t, 2.0 * previous_dt, [&](std::size_t i) { return gap[i] - 0.5 * tol; });
      if (!(dt > 0.0)) return {t, true, which};
    }
    previous_dt = dt;
    previous_t = t;
    t = std::min(1.0, t + dt);
  }
  return {t, false, MotionResult::none};
}

template <class Model>
MotionResult back_off_engine(const AabbTree& tree, Model& model, const MotionOptions& options) {
  check_motion_options(options);
  std::size_t hit = model.colliding(tree, 0.0, MotionResult::none);
  if (hit == MotionResult::none) return {0.0, false, MotionResult::none};
  double lo = 0.0, previous_dt = 1.0;
  const double probe = options.back_off_step;
  while (lo < 1.0) {
    double dt = 0.0;
    if (model.straight()) {
      dt = model.speed() > 0.0 ? std::min(1.0 - lo, probe / model.speed()) : 1.0 - lo;
    } else {
      dt = model.step(lo, 2.0 * previous_dt, [&](std::size_t) { return probe; });
      if (!(dt > 0.0)) break;
    }
    previous_dt = dt;
    const double hi = std::min(1.0, lo + dt);
    const std::size_t c = model.colliding(tree, hi, hit);
    if (c == MotionResult::none) {
      // Bisect [lo (touching), hi (free)] to the tolerance; answer the free end.
      double touching = lo, free_t = hi;
      while (model.max_bound(touching, free_t) > options.tolerance && free_t - touching > 1e-15) {
        const double mid = 0.5 * (touching + free_t);
        const std::size_t m = model.colliding(tree, mid, hit);
        if (m == MotionResult::none) {
          free_t = mid;
        } else {
          touching = mid;
          hit = m;
        }
      }
      return {free_t, false, hit};
    }
    hit = c;
    lo = hi;
  }
  return {lo, true, hit};
}

template <class Path>
auto shape_pose_of(Path& path) {
  if constexpr (ShapePath<Path>) {
    return [&path](double t, std::size_t i) -> Pose { return path(t, i); };
  } else {
    return [&path](double t, std::size_t) -> Pose { return path(t); };
  }
}

inline auto line_pose_of(const Pose& start, const Vec3& translation) {
  return [start, translation](double t, std::size_t) -> Pose {
    Pose p = start;
    p.translation() += t * translation;
    return p;
  };
}

}  // namespace detail

/// Translates the set (its frame starting at `start`, object frame) by t * `translation`
/// for t from 0 up to 1 and stops before it touches the mesh: the answer's t leaves every
/// shape free and the nearest within `tolerance` of the mesh (so the true contact lies
/// within tolerance / |translation| further on); t = 1 and no contact when the whole way is
/// free; t = 0 and contact when the set starts touching. A shape within tolerance of the
/// mesh counts as touching even where the path would carry it away, so leave out of the
/// set links already resting on the object. Allocates a few small buffers per call, none
/// per step. Throws `Error` for bad options.
inline MotionResult approach_until_contact(const AabbTree& tree,
                                           std::span<const PlacedShape> shapes,
                                           const Pose& start, const Vec3& translation,
                                           const MotionOptions& options = {}) {
  detail::MotionModel model(shapes, detail::line_pose_of(start, translation), translation.norm());
  return detail::approach_engine(tree, model, options);
}

/// `approach_until_contact` along a path (`path(t)` or `path(t, i)`, see the file comment).
template <class Path>
  requires SetPath<Path> || ShapePath<Path>
MotionResult approach_until_contact(const AabbTree& tree, std::span<const PlacedShape> shapes,
                                    Path&& path, const MotionOptions& options = {}) {
  detail::MotionModel model(shapes, detail::shape_pose_of(path), -1.0);
  return detail::approach_engine(tree, model, options);
}

/// The reverse: the smallest t in [0, 1] at which the set, translated from `start` by
/// t * `translation`, no longer touches the mesh. t = 0 and no contact when it starts
/// free; t = 1 and contact when it never comes free. Throws `Error` for bad options.
inline MotionResult back_off_until_free(const AabbTree& tree,
                                        std::span<const PlacedShape> shapes, const Pose& start,
                                        const Vec3& translation,
                                        const MotionOptions& options = {}) {
  detail::MotionModel model(shapes, detail::line_pose_of(start, translation), translation.norm());
  return detail::back_off_engine(tree, model, options);
}

/// `back_off_until_free` along a path (`path(t)` or `path(t, i)`).
template <class Path>
  requires SetPath<Path> || ShapePath<Path>
MotionResult back_off_until_free(const AabbTree& tree, std::span<const PlacedShape> shapes,
                                 Path&& path, const MotionOptions& options = {}) {
  detail::MotionModel model(shapes, detail::shape_pose_of(path), -1.0);
  return detail::back_off_engine(tree, model, options);
}

}  // namespace graspdb
