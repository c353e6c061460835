#pragma once
/// \file
/// Closed-form coefficients of the 3D Zernike functions, derived here from the classical
/// Legendre and Jacobi formulas, in long double (the tables are built once per order).
///
/// Z_nl^m(x) = R_nl(|x|) Y_l^m(x / |x|), n - l = 2k even, 0 <= m <= l:
///  - Y_l^m = N_lm P_l^m(cos theta) e^{i m phi}, N_lm = sqrt((2l + 1) / (4 pi) (l - m)! /
///    (l + m)!), P_l^m with the Condon-Shortley phase, so Y_l^-m = (-1)^m conj(Y_l^m) (the
///    convention of std::sph_legendre).
///  - The solid harmonic |x|^l Y_l^m is the polynomial N_lm (-1)^m 2^-l sum_j (-1)^j C(l, j)
///    C(2l - 2j, l) (l - 2j)! / (l - 2j - m)! (x + i y)^m z^(l - 2j - m) |x|^(2j), from
///    P_l(t) = 2^-l sum_j (-1)^j C(l, j) C(2l - 2j, l) t^(l - 2j) differentiated m times, with
///    (1 - t^2)^(m/2) |x|^m e^{i m phi} = (x + i y)^m for t = z / |x|.
///  - R_nl(r) = c_nl r^l P_k^(0, l + 1/2)(2 r^2 - 1), the Jacobi polynomial in powers of
///    u = r^2: P_k^(0, b)(2u - 1) = sum_v (-1)^(k + v) C(k, v) [(b + v + 1) ... (b + v + k)]
///    / k! u^v (from the hypergeometric form and P_k^(a, b)(-x) = (-1)^k P_k^(b, a)(x)). With
///    b = l + 1/2, integral_0^1 R_nl^2 r^2 dr = c_nl^2 / (2n + 3), and c_nl = sqrt(4 pi (2n + 3)
///    / 3) gives Novotni and Klein's normalisation: 3 / (4 pi) integral over the unit ball of
///    Z_nl^m conj(Z_n'l'^m') = delta.

#include <cmath>
#include <numbers>
#include <vector>

namespace graspdb::detail {

/// Factorials 0! .. n! in long double (exact up to 25!, then correctly rounded products).
inline std::vector<long double> factorials(int n) {
  std::vector<long double> f(static_cast<std::size_t>(n) + 1, 1.0L);
  for (std::size_t i = 1; i < f.size(); ++i) f[i] = f[i - 1] * static_cast<long double>(i);
  return f;
}

/// Binomial coefficient C(n, k) from a factorial table.
inline long double binomial(const std::vector<long double>& f, int n, int k) {
  if (k < 0 || k > n) return 0.0L;
  return f[static_cast<std::size_t>(n)] /
         (f[static_cast<std::size_t>(k)] * f[static_cast<std::size_t>(n - k)]);
}

/// Coefficient of u^v in c_nl P_k^(0, l + 1/2)(2u - 1), k = (n - l) / 2: the radial polynomial
/// R_nl(r) = sum_v radial_coefficient(n, l, v) r^(l + 2v).
inline long double radial_coefficient(const std::vector<long double>& f, int n, int l, int v) {
  const int k = (n - l) / 2;
  const long double b = l + 0.5L;
  long double rising = 1.0L;  // (b + v + 1) (b + v + 2) ... (b + v + k)
  for (int i = 1; i <= k; ++i) rising *= b + v + i;
  const long double sign = (k + v) % 2 == 0 ? 1.0L : -1.0L;
  const long double norm = std::sqrt(4.0L * std::numbers::pi_v<long double> * (2 * n + 3) / 3.0L);
  return norm * sign * binomial(f, k, v) * rising / f[static_cast<std::size_t>(k)];
}

/// The factor of the j-th term of the solid harmonic |x|^l Y_l^m (see the file comment),
/// normalisation and phase included: N_lm (-1)^m 2^-l (-1)^j C(l, j) C(2l - 2j, l)
/// (l - 2j)! / (l - 2j - m)!.
inline long double harmonic_term(const std::vector<long double>& f, int l, int m, int j) {
  const long double norm =
      std::sqrt((2 * l + 1) / (4.0L * std::numbers::pi_v<long double>) *
                f[static_cast<std::size_t>(l - m)] / f[static_cast<std::size_t>(l + m)]);
  const long double sign = (m + j) % 2 == 0 ? 1.0L : -1.0L;
  return norm * sign * std::ldexp(1.0L, -l) * binomial(f, l, j) * binomial(f, 2 * l - 2 * j, l) *
         f[static_cast<std::size_t>(l - 2 * j)] / f[static_cast<std::size_t>(l - 2 * j - m)];
}

}  // namespace graspdb::detail
