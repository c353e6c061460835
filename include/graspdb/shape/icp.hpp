#pragma once
/// \file
/// ICP refinement of a PCA alignment (the paper names poor alignment as the database
/// planner's main loss and suggests ICP). Point-to-point, rotation only: the centres of mass
/// stay co-located as in the CGDB's `alignment` table (a rotation only), and each iteration
/// solves the orthogonal Procrustes problem about the model's centre (Kabsch, by SVD).
///
/// Points are sampled on the neighbour's surface (area-weighted, from a seed: deterministic),
/// mapped into the model's frame by the current alignment, scaled about the model's centre
/// by `scale` (the ratio of the two models' sizes, so that models of different sizes still
/// match), and paired with their closest points on the model (`collision/closest_point.hpp`,
/// the model's AABB tree). Only the `trim` fraction of closest pairs counts in each iteration,
/// so a hole in the model (a range scan's) or a part the neighbour lacks does not drag the fit.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/SVD>

#include "graspdb/collision/closest_point.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// Settings of `refine_alignment_icp`.
struct IcpOptions {
  /// Points sampled on the neighbour's surface.
  int samples = 160;
  /// At most this many iterations.
  int iterations = 15;
  /// The fraction of pairs, closest first, that each iteration fits (0, 1].
  double trim = 0.9;
  /// Stop once an iteration rotates by less than this (rad).
  double tolerance = 1e-5;
  /// Seed of the surface sampling.
  std::uint64_t seed = 0;
};

/// A refined alignment.
struct IcpResult {
  /// Neighbour frame to model frame, as `pca_alignment` (`alignment * p_neighbour = p_model`).
  Pose alignment = Pose::Identity();
  /// Which of the starting alignments the refinement began from (the one fitting best).
  int start = 0;
  /// Trimmed RMS distance (m) between the mapped samples and the model, at that start and at
  /// the end (in the scaled matching space: divide by `scale` for the neighbour's size).
  double rms_start = 0.0;
  double rms = 0.0;
  int iterations = 0;
};

/// `count` points on the surface of `mesh`, area-weighted, drawn from `seed` (the same points
/// on every platform). Throws `Error` for a mesh without area or a negative count.
inline std::vector<Vec3> sample_surface(const TriMesh& mesh, int count, std::uint64_t seed) {
  validate(mesh, "mesh");
  if (count < 0) throw Error("sample_surface", "count", "must be non-negative");
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [a, b, c] = mesh.corners(t);
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  if (!(total > 0.0)) throw Error("mesh", "", "has no triangle of positive area");
  Rng rng(seed);
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double pick = rng.uniform() * total;
    const std::size_t t = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) -
                                 cumulative.begin()),
        cumulative.size() - 1);
    const auto [a, b, c] = mesh.corners(t);
    const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    points.push_back((1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c);
  }
  return points;
}

namespace detail {

/// The trimmed pairs of `samples` under `alignment`: fills `mapped`, `closest` and `distance`,
/// returns the trimmed RMS and the distance threshold of the kept pairs.
struct IcpPairs {
  std::vector<Vec3> mapped, closest;
  std::vector<double> distance, sorted;
};

inline double icp_pairs(std::span<const Vec3> samples, const Object& model, const Pose& alignment,
                        double scale, double trim, IcpPairs& pairs, double& threshold) {
  const Vec3 c = model.center();
  pairs.mapped.resize(samples.size());
  pairs.closest.resize(samples.size());
  pairs.distance.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Vec3 x = c + scale * (alignment * samples[i] - c);
    const auto hit = closest_point(model.tree(), x);
    pairs.mapped[i] = x;
    pairs.closest[i] = hit ? hit->point : x;
    pairs.distance[i] = hit ? hit->distance : 0.0;
  }
  pairs.sorted = pairs.distance;
  const std::size_t keep = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(trim * static_cast<double>(samples.size()))), 1, samples.size());
  std::nth_element(pairs.sorted.begin(), pairs.sorted.begin() + static_cast<std::ptrdiff_t>(keep - 1),
                   pairs.sorted.end());
  threshold = pairs.sorted[keep - 1];
  double sum = 0.0;
  std::size_t n = 0;
  for (const double d : pairs.distance) {
    if (d <= threshold) {
      sum += d * d;
      ++n;
    }
  }
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(n, 1)));
}

}  // namespace detail

/// Refines an alignment of `neighbour` (its mesh, in the frame its grasps are stored in) to
/// `model` by rotation-only ICP about the model's centre of mass. Of the `starts` (e.g. the
/// four `pca_alignment_candidates`), the one whose samples fit the model best (trimmed RMS)
/// is refined. `scale` maps the neighbour's size onto the model's for the matching (e.g. the
/// ratio of their approximate radii); the returned alignment itself is rigid. Deterministic.
/// Throws `Error` for no start, a non-positive scale or trim outside (0, 1].
inline IcpResult refine_alignment_icp(const TriMesh& neighbour, const Object& model,
                                      std::span<const Pose> starts, double scale,
                                      const IcpOptions& options = {}) {
  if (starts.empty()) throw Error("refine_alignment_icp", "starts", "needs at least one alignment");
  if (!(std::isfinite(scale) && scale > 0.0)) {
    throw Error("refine_alignment_icp", "scale", "must be positive and finite");
  }
  if (!(options.trim > 0.0 && options.trim <= 1.0) || options.samples < 3 || options.iterations < 0) {
    throw Error("IcpOptions", "", "needs trim in (0, 1], at least 3 samples, iterations >= 0");
  }
  const std::vector<Vec3> samples = sample_surface(neighbour, options.samples, options.seed);
  detail::IcpPairs pairs;
  double threshold = 0.0;
  IcpResult result;
  result.rms_start = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < starts.size(); ++s) {
    if (!starts[s].matrix().allFinite()) throw Error("refine_alignment_icp", "starts", "a start is not finite");
    const double rms = detail::icp_pairs(samples, model, starts[s], scale, options.trim, pairs, threshold);
    if (rms < result.rms_start) {
      result.rms_start = rms;
      result.start = static_cast<int>(s);
    }
  }
  const Vec3 c = model.center();
  Pose t = starts[static_cast<std::size_t>(result.start)];
  result.rms = detail::icp_pairs(samples, model, t, scale, options.trim, pairs, threshold);
  for (int it = 0; it < options.iterations; ++it) {
    Mat3 h = Mat3::Zero();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (pairs.distance[i] <= threshold) h += (pairs.mapped[i] - c) * (pairs.closest[i] - c).transpose();
    }
    const Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 d = Mat3::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    const Mat3 r = svd.matrixV() * d * svd.matrixU().transpose();
    Pose next = Pose::Identity();
    next.linear() = r * t.linear();
    next.translation() = c + r * (t.translation() - c);
    const double rms = detail::icp_pairs(samples, model, next, scale, options.trim, pairs, threshold);
    ++result.iterations;
    if (!(rms <= result.rms)) break;  // no longer improving: keep the better alignment
    t = next;
    result.rms = rms;
    const double angle = Eigen::AngleAxisd(r).angle();
    if (angle < options.tolerance) break;
  }
  result.alignment = t;
  return result;
}

}  // namespace graspdb
