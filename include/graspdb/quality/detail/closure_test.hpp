#pragma once
/// \file
/// The fast form-closure decision with certificates both ways.
///
/// The origin is strictly inside conv(W) iff the w_i positively span R^6, i.e. iff rank W = 6
/// and some strictly positive combination sum lambda_i w_i vanishes; with lambda = 1 + x that
/// is: -sum w_i lies in the cone of the w_i, which non-negative least squares decides.
/// Because closure is defined with a margin (epsilon > closure_margin * scale), each verdict
/// carries a certificate on epsilon:
/// - not closure: the NNLS residual direction d has w_i . d <= 0 for all i (KKT), and
///   epsilon <= max_i w_i . d for any unit d, which is checked to be <= the margin;
/// - closure: for any unit d, with a_i = w_i . d, 1 <= lambda_i <= L and
///   |sum lambda_i a_i| <= rho = |sum lambda_i w_i|,
///     s_min(W)^2 <= sum a_i^2 <= scale * sum |a_i| <= scale * ((1 + L) n max_i a_i + rho),
///   so epsilon = min_d max_i a_i >= (s_min^2 / scale - rho) / ((1 + L) n), and
///   s_min^2 >= 1 / trace((W W^T)^-1) from a Cholesky factor (minus a round-off allowance).
/// When neither bound clears the margin the test says `uncertain` and the caller computes
/// epsilon exactly.

#include <algorithm>
#include <limits>

#include <Eigen/Cholesky>

#include "graspdb/quality/detail/nnls.hpp"
#include "graspdb/quality/wrench_space.hpp"

namespace graspdb::detail {

enum class ClosureVerdict { closure, not_closure, uncertain };

/// Decides closure for a full-dimensional set (see `affine_span`) of largest norm `scale`.
inline ClosureVerdict closure_verdict(const WrenchColumns& w, double scale,
                                      NnlsScratch& s) noexcept {
  const double margin = closure_margin * scale;
  const Eigen::Index n = w.cols();
  const Wrench b = -w.rowwise().sum();
  nnls(w, b, 1e-13 * scale * (b.norm() + scale), s);
  Wrench combination = Wrench::Zero();
  for (Eigen::Index i = 0; i < n; ++i) combination += (1.0 + s.x[i]) * w.col(i);
  const double rho = combination.norm();
  const double largest = s.x.maxCoeff() + 1.0;

  Eigen::Matrix<double, 6, 6> gram;
  gram.setZero();
  gram.selfadjointView<Eigen::Lower>().rankUpdate(w);
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(gram);
  if (llt.info() == Eigen::Success) {
    const Eigen::Matrix<double, 6, 6> inverse_factor =
        llt.matrixL().solve(Eigen::Matrix<double, 6, 6>::Identity());
    const double smallest =
        1.0 / inverse_factor.squaredNorm() - 1e-13 * gram.trace();
    const double lower = (smallest / scale - rho) / ((1.0 + largest) * static_cast<double>(n));
    if (lower > margin) return ClosureVerdict::closure;
  }
  if (rho > 0.0) {
    const Wrench d = -combination / rho;
    double support = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i) support = std::max(support, d.dot(w.col(i)));
    if (support <= margin) return ClosureVerdict::not_closure;
  }
  return ClosureVerdict::uncertain;
}

}  // namespace graspdb::detail
