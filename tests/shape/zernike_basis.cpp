// Specification of the Zernike tables: the layout of moments and invariants, orthonormality
// of the radial polynomials, and the moment transform on exact geometric moments of balls
// (the indicator of the unit ball is Z_00 itself, so all its other moments vanish: the
// cancellations in the tables must leave nothing behind).

#include "graspdb/shape/zernike_basis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <thread>
#include <vector>

namespace graspdb {
namespace {

using std::numbers::pi;

// Gauss-Legendre nodes and weights on [0, 1] (Golub-Welsch would do; Newton on P_n is enough).
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(static_cast<std::size_t>(n), 0.0);
  weights.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    nodes[static_cast<std::size_t>(i)] = 0.5 * (x + 1.0);
    weights[static_cast<std::size_t>(i)] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2 / (...) / 2
  }
}

// Exact moments of the solid ball of `radius` <= 1 about its centre: integral of
// x^2a y^2b z^2c = 2 G(a+1/2) G(b+1/2) G(c+1/2) / G(a+b+c+3/2) * radius^(2(a+b+c)+3) /
// (2(a+b+c)+3); odd powers vanish.
GeometricMoments ball_moments(int order, double radius) {
  GeometricMoments g(order);
  for (int r = 0; r <= order; r += 2) {
    for (int s = 0; r + s <= order; s += 2) {
      for (int t = 0; r + s + t <= order; t += 2) {
        const double a = r / 2, b = s / 2, c = t / 2, d = a + b + c;
        const double sphere = 2.0 * std::tgamma(a + 0.5) * std::tgamma(b + 0.5) *
                              std::tgamma(c + 0.5) / std::tgamma(d + 1.5);
        g(r, s, t) = sphere * std::pow(radius, 2 * d + 3) / (2 * d + 3);
      }
    }
  }
  return g;
}

TEST(ZernikeBasis, Order20Has121InvariantsAnd946Moments) {
  const ZernikeBasis& basis = zernike_basis(20);
  EXPECT_EQ(basis.order(), 20);
  EXPECT_EQ(basis.invariant_count(), 121u);
  EXPECT_EQ(ZernikeBasis::invariant_count(20), 121u);
  EXPECT_EQ(basis.moment_count(), 946u);
  // (N/2 + 1)^2 invariants at even N, (N+1)(N+3)/4 at odd N.
  for (int order = 0; order <= ZernikeBasis::max_order; ++order) {
    const std::size_t expected = order % 2 == 0 ? (order / 2 + 1) * (order / 2 + 1)
                                                : (order + 1) * (order + 3) / 4;
    EXPECT_EQ(ZernikeBasis::invariant_count(order), expected) << order;
  }
}

TEST(ZernikeBasis, InvariantsAreOrderedByNThenL) {
  const ZernikeBasis& basis = zernike_basis(20);
  const auto orders = basis.invariant_orders();
  ASSERT_EQ(orders.size(), 121u);
  std::size_t index = 0;
  std::size_t moment = 0;
  for (int n = 0; n <= 20; ++n) {
    for (int l = n % 2; l <= n; l += 2, ++index) {
      EXPECT_EQ(orders[index][0], n);
      EXPECT_EQ(orders[index][1], l);
      EXPECT_EQ(ZernikeBasis::invariant_index(n, l), index);
      for (int m = 0; m <= l; ++m, ++moment) EXPECT_EQ(basis.moment_index(n, l, m), moment);
    }
  }
  EXPECT_EQ(moment, basis.moment_count());
}

TEST(ZernikeBasis, RadialPolynomialsAreOrthonormalOnTheUnitBall) {
  // integral_0^1 R_nl R_n'l r^2 dr = (4 pi / 3) delta_nn': with the unit-norm Y_l^m this is
  // 3 / (4 pi) integral over the ball of Z conj(Z') = delta.
  const ZernikeBasis& basis = zernike_basis(20);
  std::vector<double> nodes, weights;
  gauss_legendre(40, nodes, weights);  // exact for polynomials of degree 79
  double worst = 0.0;
  for (int l = 0; l <= 20; ++l) {
    for (int n = l; n <= 20; n += 2) {
      for (int n2 = l; n2 <= 20; n2 += 2) {
        double integral = 0.0;
        for (std::size_t q = 0; q < nodes.size(); ++q) {
          const double r = nodes[q];
          integral += weights[q] * basis.radial(n, l, r) * basis.radial(n2, l, r) * r * r;
        }
        const double expected = n == n2 ? 4.0 * pi / 3.0 : 0.0;
        worst = std::max(worst, std::abs(integral - expected));
      }
    }
  }
  // The power form's rounding near r = 1 (coefficients of 1e7 that cancel) sets the bound.
  EXPECT_LT(worst, 5e-9);
}

TEST(ZernikeBasis, RadialPolynomialsMatchTheJacobiRecurrence) {
  // R_nl(r) = sqrt(4 pi (2n+3) / 3) r^l P_k^(0, l+1/2)(2 r^2 - 1), P by the three-term
  // recurrence (Abramowitz and Stegun 22.7.1).
  const ZernikeBasis& basis = zernike_basis(20);
  const auto jacobi = [](int k, double a, double b, double x) {
    double p0 = 1.0, p1 = (a + 1) + (a + b + 2) * (x - 1) / 2;
    if (k == 0) return p0;
    for (int j = 2; j <= k; ++j) {
      const double c = 2 * j + a + b;
      const double p2 = ((c - 1) * (c * (c - 2) * x + a * a - b * b) * p1 -
                         2 * (j + a - 1) * (j + b - 1) * c * p0) /
                        (2 * j * (j + a + b) * (c - 2));
      p0 = p1;
      p1 = p2;
    }
    return p1;
  };
  for (const auto& [n, l] : basis.invariant_orders()) {
    for (const double r : {0.0, 0.13, 0.5, 0.77, 0.96, 1.0}) {
      const double expected = std::sqrt(4.0 * pi * (2 * n + 3) / 3.0) * std::pow(r, l) *
                              jacobi((n - l) / 2, 0.0, l + 0.5, 2 * r * r - 1);
      EXPECT_NEAR(basis.radial(n, l, r), expected, 1e-8 * (1.0 + std::abs(expected)))
          << "n " << n << " l " << l << " r " << r;
    }
  }
}

TEST(ZernikeBasis, TheUnitBallHasOnlyOmega000) {
  // The indicator of the unit ball is Z_00 = 1: Omega_000 = 1 and every other moment is 0,
  // although the tables' terms reach 1e6 and more and cancel. The whole ball is the worst
  // case of that cancellation (its moments of high degree are the largest): 8e-10 remains at
  // order 20, 4e-6 at order 30.
  for (const int order : {10, 20, 30}) {
    const ZernikeBasis& basis = zernike_basis(order);
    std::vector<std::complex<double>> omega(basis.moment_count());
    basis.moments(ball_moments(order, 1.0), omega);
    EXPECT_NEAR(omega[0].real(), 1.0, 1e-13);
    EXPECT_NEAR(omega[0].imag(), 0.0, 1e-13);
    double worst = 0.0;
    for (std::size_t i = 1; i < omega.size(); ++i) worst = std::max(worst, std::abs(omega[i]));
    EXPECT_LT(worst, order <= 20 ? 2e-9 : 1e-5) << "order " << order;
  }
}

TEST(ZernikeBasis, ASmallerBallHasOnlyRadialMoments) {
  // For the ball of radius a, Omega_n00 = 3 / sqrt(4 pi) integral_0^a R_n0(r) r^2 dr, and every
  // moment with l > 0 vanishes.
  const double a = 0.645;
  const ZernikeBasis& basis = zernike_basis(20);
  std::vector<std::complex<double>> omega(basis.moment_count());
  basis.moments(ball_moments(20, a), omega);
  std::vector<double> nodes, weights;
  gauss_legendre(30, nodes, weights);
  for (const auto& [n, l] : basis.invariant_orders()) {
    for (int m = 0; m <= l; ++m) {
      const std::complex<double> value = omega[basis.moment_index(n, l, m)];
      if (l > 0) {
        EXPECT_LT(std::abs(value), 1e-11) << n << " " << l << " " << m;
        continue;
      }
      double integral = 0.0;
      for (std::size_t q = 0; q < nodes.size(); ++q) {
        const double r = a * nodes[q];
        integral += a * weights[q] * basis.radial(n, 0, r) * r * r;
      }
      EXPECT_NEAR(value.real(), 3.0 / std::sqrt(4.0 * pi) * integral, 1e-11) << n;
      EXPECT_NEAR(value.imag(), 0.0, 1e-11) << n;
    }
  }
}

TEST(ZernikeBasis, TheSharedBasisIsBuiltOnceForAllThreads) {
  const ZernikeBasis* seen[4] = {};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back([&seen, t] { seen[t] = &zernike_basis(16); });
  for (std::thread& t : threads) t.join();
  for (const ZernikeBasis* b : seen) EXPECT_EQ(b, &zernike_basis(16));
  EXPECT_NE(&zernike_basis(16), &zernike_basis(18));
}

TEST(ZernikeBasis, BadArgumentsAreErrors) {
  EXPECT_THROW(ZernikeBasis(-1), Error);
  EXPECT_THROW(ZernikeBasis(ZernikeBasis::max_order + 1), Error);
  EXPECT_THROW(zernike_basis(31), Error);
  const ZernikeBasis& basis = zernike_basis(20);
  std::vector<std::complex<double>> omega(basis.moment_count());
  EXPECT_THROW(basis.moments(GeometricMoments(18), omega), Error);
  std::vector<std::complex<double>> short_output(10);
  EXPECT_THROW(basis.moments(GeometricMoments(20), short_output), Error);
  std::vector<double> invariants(120);
  EXPECT_THROW(basis.invariants(omega, invariants), Error);
  EXPECT_THROW(GeometricMoments(-1), Error);
}

}  // namespace
}  // namespace graspdb
