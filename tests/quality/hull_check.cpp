// Independent checks of the hulls behind the metrics, by linear programming rather than by
// another hull: Qhull's facets are supporting hyperplanes of the wrench set (the support value
// in each facet normal equals the facet offset, and no wrench lies outside any facet), and the
// fast epsilon is the inscribed radius: shooting a ray from the origin (a small simplex LP)
// meets the boundary exactly at epsilon along the certifying normal, and no nearer in any
// other direction.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "graspdb/quality/detail/expanding_polytope.hpp"
#include "graspdb/quality/epsilon.hpp"
#include "quality_support.hpp"

namespace graspdb {
namespace {

// max c . x subject to A x = b, x >= 0, b >= 0: the two-phase tableau simplex with Bland's
// rule (which cannot cycle). Returns -inf when infeasible, +inf when unbounded.
double simplex_maximum(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                       const Eigen::VectorXd& c) {
  const Eigen::Index m = a.rows(), n = a.cols();
  const double tol = 1e-12;
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(m + 1, n + m + 1);
  t.topLeftCorner(m, n) = a;
  t.block(0, n, m, m).setIdentity();
  t.topRightCorner(m, 1) = b;
  std::vector<Eigen::Index> basis(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i) basis[static_cast<std::size_t>(i)] = n + i;

  const auto pivot = [&](Eigen::Index row, Eigen::Index col) {
    t.row(row) /= t(row, col);
    for (Eigen::Index i = 0; i <= m; ++i) {
      if (i != row && t(i, col) != 0.0) t.row(i) -= t(i, col) * t.row(row);
    }
    basis[static_cast<std::size_t>(row)] = col;
  };
  // Reduced costs r_j = c_B B^-1 A_j - c_j in the last row; enter the lowest j with r_j < 0.
  const auto optimise = [&](Eigen::Index columns) {
    while (true) {
      Eigen::Index enter = -1;
      for (Eigen::Index j = 0; j < columns; ++j) {
        if (t(m, j) < -tol) {
          enter = j;
          break;
        }
      }
      if (enter < 0) return true;
      Eigen::Index leave = -1;
      double best = 0.0;
      for (Eigen::Index i = 0; i < m; ++i) {
        if (t(i, enter) > tol) {
          const double ratio = t(i, n + m) / t(i, enter);
          if (leave < 0 || ratio < best - tol ||
              (ratio <= best + tol && basis[static_cast<std::size_t>(i)] <
                                          basis[static_cast<std::size_t>(leave)])) {
            leave = i;
            best = ratio;
          }
        }
      }
      if (leave < 0) return false;
      pivot(leave, enter);
    }
  };

  // Phase I: maximise -sum of the artificials.
  t.row(m).setZero();
  for (Eigen::Index i = 0; i < m; ++i) t.row(m) -= t.row(i);
  t.block(m, n, 1, m).setZero();
  optimise(n + m);
  if (t(m, n + m) < -1e-9) return -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < m; ++i) {
    if (basis[static_cast<std::size_t>(i)] < n) continue;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (std::abs(t(i, j)) > 1e-9) {
        pivot(i, j);
        break;
      }
    }
  }
  // Phase II on the real objective, artificial columns excluded.
  t.row(m).setZero();
  t.block(m, 0, 1, n) = -c.transpose();
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index k = basis[static_cast<std::size_t>(i)];
    if (k < n) t.row(m) += c[k] * t.row(i);
  }
  if (!optimise(n)) return std::numeric_limits<double>::infinity();
  return t(m, n + m);
}

// The distance from the origin to the hull boundary along the unit direction d:
// max s such that s d = sum l_i w_i with sum l_i = 1, l >= 0.
double ray_to_boundary(const std::vector<Wrench>& w, const Wrench& d) {
  const auto n = static_cast<Eigen::Index>(w.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(7, n + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.block<6, 1>(0, i) = w[static_cast<std::size_t>(i)];
    a(6, i) = 1.0;
  }
  a.block<6, 1>(0, n) = -d;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(7);
  b[6] = 1.0;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n + 1);
  c[n] = 1.0;
  return simplex_maximum(a, b, c);
}

std::vector<std::vector<Wrench>> closure_sets(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<Wrench>> sets;
  while (static_cast<int>(sets.size()) < count) {
    auto w = testing::wrenches(PointWithFriction<8>{},
                               testing::sphere_grasp(rng, 3 + static_cast<int>(rng() % 2), 0.7));
    if (epsilon_quality(w) > 0.0) sets.push_back(std::move(w));
  }
  return sets;
}

TEST(SimplexLp, SolvesAHandCheckedProgramme) {
  // max x0 + x1 s.t. x0 + 2 x1 + x2 = 4, 3 x0 + x1 + x3 = 6: the vertex x0 = 8/5, x1 = 6/5
  // (both slacks 0) gives 14/5.
  Eigen::MatrixXd a(2, 4);
  a << 1, 2, 1, 0, 3, 1, 0, 1;
  Eigen::VectorXd b(2), c(4);
  b << 4, 6;
  c << 1, 1, 0, 0;
  EXPECT_NEAR(simplex_maximum(a, b, c), 14.0 / 5.0, 1e-12);
}

TEST(SimplexLp, RayShootingFindsTheCrossPolytopeFacet) {
  // conv(+-e_k) is |x|_1 <= 1: along d the boundary is at 1 / |d|_1.
  std::vector<Wrench> w;
  for (int k = 0; k < 6; ++k) {
    w.push_back(Wrench::Unit(k));
    w.push_back(-Wrench::Unit(k));
  }
  Wrench d;
  d << 1, 2, 0, -1, 0.5, 0;
  d.normalize();
  EXPECT_NEAR(ray_to_boundary(w, d), 1.0 / d.lpNorm<1>(), 1e-12);
}

TEST(HullCheck, QhullFacetsAreSupportingHyperplanesOfTheWrenches) {
  for (const auto& w : closure_sets(10, 31)) {
    const detail::QhullHull hull(w, false);
    ASSERT_TRUE(hull.ok());
    const double scale = wrench_scale(w);
    hull.for_each_facet([&](const double* normal, double offset) {
      const Eigen::Map<const Wrench> n(normal);
      double support = -1e300;
      int on_facet = 0;
      for (const Wrench& x : w) {
        const double value = n.dot(x);
        support = std::max(support, value);
        EXPECT_LE(value + offset, 1e-12 * scale);
        if (value + offset > -1e-9 * scale) ++on_facet;
      }
      EXPECT_NEAR(support, -offset, 1e-12 * scale);
      EXPECT_GE(on_facet, 6);
    });
  }
}

TEST(HullCheck, RayFromTheOriginMeetsTheBoundaryAtEpsilonAlongTheNearestNormal) {
  detail::ExpandingPolytope polytope;
  detail::WrenchMatrix residual;
  for (const auto& w : closure_sets(20, 32)) {
    const double scale = wrench_scale(w);
    const auto columns = detail::columns(w);
    const auto span = detail::affine_span(columns, closure_margin * scale, residual);
    const detail::PolytopeResult r = polytope.run(columns, scale, span);
    ASSERT_EQ(r.outcome, detail::PolytopeOutcome::converged);
    EXPECT_NEAR(ray_to_boundary(w, r.normal), r.epsilon, 1e-9 * r.epsilon);
  }
}

TEST(HullCheck, NoDirectionReachesTheBoundaryNearerThanEpsilon) {
  std::mt19937_64 rng(33);
  std::normal_distribution<double> gauss;
  for (const auto& w : closure_sets(10, 34)) {
    const double epsilon = epsilon_quality(w);
    double nearest = 1e300;
    for (int i = 0; i < 200; ++i) {
      Wrench d;
      for (int k = 0; k < 6; ++k) d[k] = gauss(rng);
      nearest = std::min(nearest, ray_to_boundary(w, d.normalized()));
    }
    EXPECT_GE(nearest, epsilon * (1.0 - 1e-9));
  }
}

}  // namespace
}  // namespace graspdb
