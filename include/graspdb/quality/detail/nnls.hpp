#pragma once
/// \file
/// Lawson-Hanson non-negative least squares for a 6 x n matrix: min |A x - b| over x >= 0.
/// At most 6 columns are ever passive (they stay linearly independent), so every
/// sub-problem is a fixed-size, allocation-free normal-equation solve.

#include <array>
#include <vector>

#include <Eigen/Cholesky>

#include "graspdb/quality/detail/wrench_set.hpp"

namespace graspdb::detail {

struct NnlsScratch {
  Eigen::VectorXd x;
  Eigen::VectorXd gradient;
  std::vector<char> passive;
};

/// Solves into `s.x` (size n). `tolerance` is the gradient level below which a column is not
/// worth adding. Returns the number of outer iterations.
inline int nnls(const WrenchColumns& a, const Wrench& b, double tolerance,
                NnlsScratch& s) noexcept {
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  const Eigen::Index n = a.cols();
  s.x.setZero(n);
  s.passive.assign(static_cast<std::size_t>(n), 0);
  std::array<Eigen::Index, 6> set{};
  int k = 0;
  Wrench r = b;
  int outer = 0;
  for (; outer < 3 * n; ++outer) {
    s.gradient.noalias() = a.transpose() * r;
    Eigen::Index enter = -1;
    double best = tolerance;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!s.passive[static_cast<std::size_t>(i)] && s.gradient[i] > best) {
        best = s.gradient[i];
        enter = i;
      }
    }
    if (enter < 0 || k == 6) break;
    set[static_cast<std::size_t>(k++)] = enter;
    s.passive[static_cast<std::size_t>(enter)] = 1;
    bool stalled = false;
    for (int inner = 0; inner < 3 * n; ++inner) {
      Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> cols(6, k);
      for (int t = 0; t < k; ++t) cols.col(t) = a.col(set[static_cast<std::size_t>(t)]);
      const Small normal = cols.transpose() * cols;
      const Eigen::LLT<Small> llt(normal);
      SmallVec z = cols.transpose() * b;
      if (llt.info() != Eigen::Success) {
        stalled = true;
        break;
      }
      z = llt.solve(z);
      if (inner == 0 && !(z[k - 1] > 0.0)) {
        stalled = true;
        break;
      }
      if ((z.array() > 0.0).all()) {
        for (int t = 0; t < k; ++t) s.x[set[static_cast<std::size_t>(t)]] = z[t];
        break;
      }
      double alpha = 1.0;
      int blocking = -1;
      for (int t = 0; t < k; ++t) {
        if (z[t] <= 0.0) {
          const double xt = s.x[set[static_cast<std::size_t>(t)]];
          const double step = xt / (xt - z[t]);
          if (blocking < 0 || step < alpha) {
            alpha = step;
            blocking = t;
          }
        }
      }
      int kept = 0;
      for (int t = 0; t < k; ++t) {
        const Eigen::Index i = set[static_cast<std::size_t>(t)];
        double& xi = s.x[i];
        xi += alpha * (z[t] - xi);
        if (t == blocking || xi <= 0.0) {
          xi = 0.0;
          s.passive[static_cast<std::size_t>(i)] = 0;
        } else {
          set[static_cast<std::size_t>(kept++)] = i;
        }
      }
      k = kept;
      if (k == 0) break;
    }
    if (stalled) {
      s.passive[static_cast<std::size_t>(set[static_cast<std::size_t>(k - 1)])] = 0;
      s.x[set[static_cast<std::size_t>(k - 1)]] = 0.0;
      --k;
      break;
    }
    r = b;
    for (int t = 0; t < k; ++t) {
      const Eigen::Index i = set[static_cast<std::size_t>(t)];
      r -= s.x[i] * a.col(i);
    }
  }
  return outer;
}

}  // namespace graspdb::detail
