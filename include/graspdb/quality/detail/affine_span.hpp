#pragma once
/// \file
/// Greedy largest-volume simplex of a wrench set: whether the set spans 6 dimensions, and a
/// well-shaped start for the expanding polytope.

#include <array>
#include <cstddef>

#include "graspdb/quality/detail/wrench_set.hpp"

namespace graspdb::detail {

struct AffineSpan {
  /// `ok`, `flat_hull` (the points lie within `tolerance` of a hyperplane) or
  /// `rank_deficient` (that flat also passes within `tolerance` of the origin).
  QualityStatus status = QualityStatus::ok;
  /// The simplex vertices (wrench indices), valid when `status` is `ok`.
  std::array<Eigen::Index, 7> vertex{};
  /// Distance of vertex k from the affine hull of vertices 0 .. k-1 (k >= 1).
  std::array<double, 7> height{};
};

/// Picks the wrench farthest from the centroid, then repeatedly the wrench farthest from the
/// affine hull of those picked (modified Gram-Schmidt on all residuals). Every wrench lies
/// within `height[k]` of the flat through the first k vertices, so a set whose largest
/// residual drops to `tolerance` has no inscribed ball wider than that: it is treated as flat.
/// `residual` is scratch (6 x n).
inline AffineSpan affine_span(const WrenchColumns& w, double tolerance,
                              WrenchMatrix& residual) noexcept {
  AffineSpan span;
  const Eigen::Index n = w.cols();
  const Wrench centroid = w.rowwise().mean();
  Eigen::Index first = 0;
  (w.colwise() - centroid).colwise().squaredNorm().maxCoeff(&first);
  const Wrench origin = w.col(first);
  residual = w.colwise() - origin;
  span.vertex[0] = first;
  Wrench to_origin = -origin;
  for (int k = 1; k <= 6; ++k) {
    Eigen::Index pick = 0;
    const double h2 = residual.colwise().squaredNorm().maxCoeff(&pick);
    const double h = std::sqrt(h2);
    if (!(h > tolerance)) {
      span.status = to_origin.norm() <= tolerance ? QualityStatus::rank_deficient
                                                  : QualityStatus::flat_hull;
      return span;
    }
    span.vertex[k] = pick;
    span.height[k] = h;
    const Wrench q = residual.col(pick) / h;
    for (Eigen::Index i = 0; i < n; ++i) residual.col(i) -= q.dot(residual.col(i)) * q;
    to_origin -= q.dot(to_origin) * q;
  }
  return span;
}

}  // namespace graspdb::detail
