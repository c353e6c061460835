#pragma once
/// \file
/// The fixed setup of the 3D Zernike moments (Novotni and Klein, "3D Zernike descriptors for
/// content based shape retrieval", ACM Solid Modeling 2003): the coefficient tables that turn
/// geometric moments into Zernike moments, independent of the shape and built once per order.
///
/// Moments: Omega_nl^m = 3 / (4 pi) integral over the unit ball of f(x) conj(Z_nl^m(x)) dx
/// (NK eq. 3), for 0 <= l <= n <= N, n - l even, |m| <= l, with the Zernike functions
/// normalised so that 3 / (4 pi) integral Z conj(Z') = delta (formulas in
/// `shape/detail/zernike_coefficients.hpp`). Only m >= 0 is computed: for a real f,
/// Omega_nl^-m = (-1)^m conj(Omega_nl^m). Invariants: F_nl = ||Omega_nl|| = sqrt(sum over
/// m = -l..l of |Omega_nl^m|^2) (NK eq. 8), unchanged by rotations because each Omega_nl
/// transforms by a unitary Wigner matrix; (N/2 + 1)^2 of them at even N, 121 at N = 20.
///
/// How: Z_nl^m = sum_v q_nlv |x|^2v e_lm(x) with e_lm = |x|^l Y_l^m. Each polynomial
/// |x|^2v conj(e_lm) is expanded once into monomials of degree l + 2v, whose coefficients are
/// real where the power of y is even and imaginary where it is odd; applied to the geometric
/// moments they give H_lmv, and Omega_nl^m = 3 / (4 pi) sum_v q_nlv H_lmv. This is NK's chi
/// table factored into its harmonic and radial parts (never multiplied out): 52,653 monomial
/// terms and 946 short radial sums at order 20 where the chi table has 125,216 terms. The
/// radial coefficients alternate in sign and reach 5e7 at order 20, so the sums cancel by up
/// to that factor, the more the farther the model reaches out in the ball. Measured against
/// direct summation of the functions over voxels (tests/shape/zernike_direct.cpp): a torus
/// reaching radius 0.65 keeps Omega to 1e-12 of its largest moment at order 20 (4e-10 at
/// 30), an elongated model reaching 0.9 to 2e-10 (1.5e-6 at 30); the whole unit ball, the
/// worst case, to 8e-10 absolute against Omega_000 = 1 (4e-6 at 30;
/// tests/shape/zernike_basis.cpp). All far below the voxel sampling's 1e-3. The tables are
/// built in long double and held in double.

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/shape/detail/zernike_coefficients.hpp"
#include "graspdb/shape/geometric_moments.hpp"

namespace graspdb {

/// The tables of one order N. Immutable after construction: const use from any number of
/// threads is safe. Build it once (or take the shared one from `zernike_basis(order)`).
class ZernikeBasis {
 public:
  /// The largest order accepted. Beyond about 30 the cancellation in the radial sums eats
  /// most of double precision.
  static constexpr int max_order = 30;

  /// Builds the tables of order `order` in [0, 30] (about a millisecond at 20). Throws
  /// `Error` otherwise.
  explicit ZernikeBasis(int order);

  int order() const noexcept { return order_; }

  /// Number of invariants F_nl of order N: pairs 0 <= l <= n <= N with n - l even.
  static std::size_t invariant_count(int order) noexcept {
    return invariant_index(order + 1, (order + 1) % 2);
  }
  std::size_t invariant_count() const noexcept { return invariant_count(order_); }

  /// Position of F_nl in a descriptor: n ascending, then l ascending (l = n mod 2, ..., n).
  static std::size_t invariant_index(int n, int l) noexcept {
    const auto un = static_cast<std::size_t>(n);
    // Pairs of smaller n: sum over n' < n of (floor(n'/2) + 1) = n + floor(n/2) floor((n-1)/2).
    const std::size_t before = un == 0 ? 0 : un + (un / 2) * ((un - 1) / 2);
    return before + static_cast<std::size_t>(l - n % 2) / 2;
  }

  /// The (n, l) of every invariant, in descriptor order.
  std::span<const std::array<int, 2>> invariant_orders() const noexcept { return pairs_; }

  /// Number of moments Omega_nl^m with m >= 0.
  std::size_t moment_count() const noexcept { return moment_offsets_.back(); }

  /// Position of Omega_nl^m (0 <= m <= l) in the output of `moments`: (n, l) in descriptor
  /// order, then m ascending.
  std::size_t moment_index(int n, int l, int m) const noexcept {
    return moment_offsets_[invariant_index(n, l)] + static_cast<std::size_t>(m);
  }

  /// Omega_nl^m for m >= 0 from geometric moments of the same order (a function in the unit
  /// ball, `GeometricMoments`), into `out` of size `moment_count()`. Allocation-free. Throws
  /// `Error` when the orders or the size disagree.
  void moments(const GeometricMoments& geometric, std::span<std::complex<double>> out) const;

  /// F_nl from the moments `moments` computed, into `out` of size `invariant_count()`.
  void invariants(std::span<const std::complex<double>> moments, std::span<double> out) const;

  /// R_nl(r) from the radial table (n - l even, 0 <= l <= n <= order).
  double radial(int n, int l, double r) const noexcept {
    const std::size_t p = invariant_index(n, l);
    double sum = 0.0;
    double power = std::pow(r, l);
    for (std::uint32_t v = 0; v < radial_counts_[p]; ++v) {
      sum += radial_[radial_offsets_[p] + v] * power;
      power *= r * r;
    }
    return sum;
  }

 private:
  /// One monomial of an expanded |x|^2v conj(e_lm): its index in `GeometricMoments` storage.
  struct Term {
    std::uint32_t index;
    double coefficient;
  };
  /// The terms of |x|^2v conj(e_lm) for v = 0 .. (N - l) / 2: real part in
  /// [begin, imaginary), imaginary part in [imaginary, end).
  struct Block {
    std::uint32_t begin;
    std::uint32_t imaginary;
    std::uint32_t end;
  };

  int order_ = 0;
  std::vector<std::array<int, 2>> pairs_;
  std::vector<std::size_t> moment_offsets_;
  std::vector<double> radial_;  // q_nlv, pair p at radial_offsets_[p], radial_counts_[p] of them
  std::vector<std::size_t> radial_offsets_;
  std::vector<std::uint32_t> radial_counts_;
  std::vector<Term> terms_;
  std::vector<Block> blocks_;  // (l, m, v) with l ascending, then m, then v
};

inline ZernikeBasis::ZernikeBasis(int order) : order_(order) {
  if (order < 0 || order > max_order) {
    throw Error("ZernikeBasis", "order",
                "must be in [0, " + std::to_string(max_order) + "], got " + std::to_string(order));
  }
  const int big_n = order;
  const std::vector<long double> f = detail::factorials(2 * big_n + 2);

  for (int n = 0; n <= big_n; ++n) {
    for (int l = n % 2; l <= n; l += 2) pairs_.push_back({n, l});
  }
  moment_offsets_.push_back(0);
  for (const auto& [n, l] : pairs_) {
    moment_offsets_.push_back(moment_offsets_.back() + static_cast<std::size_t>(l) + 1);
    radial_offsets_.push_back(radial_.size());
    const int k = (n - l) / 2;
    radial_counts_.push_back(static_cast<std::uint32_t>(k + 1));
    for (int v = 0; v <= k; ++v) {
      radial_.push_back(static_cast<double>(detail::radial_coefficient(f, n, l, v)));
    }
  }

  // Expansion of |x|^2v conj(e_lm) into monomials x^r y^s z^t of degree d = l + 2v: the
  // product of (x - i y)^m = sum_a C(m, a) x^(m-a) (-i y)^a, z^(l - 2j - m) and the
  // multinomial expansion of (x^2 + y^2 + z^2)^(j + v).
  const auto side = static_cast<std::size_t>(big_n + 1);
  std::vector<long double> value(side * side), magnitude(side * side);
  for (int l = 0; l <= big_n; ++l) {
    for (int m = 0; m <= l; ++m) {
      for (int v = 0; 2 * v <= big_n - l; ++v) {
        const int d = l + 2 * v;
        std::fill(value.begin(), value.end(), 0.0L);
        std::fill(magnitude.begin(), magnitude.end(), 0.0L);
        for (int j = 0; 2 * j <= l - m; ++j) {
          const long double cj = detail::harmonic_term(f, l, m, j);
          const int big_k = j + v;
          for (int a = 0; a <= m; ++a) {
            // (-i)^a: +1, -i, -1, +i for a = 0, 1, 2, 3 (mod 4); the i is implied by s odd.
            const long double phase = (a % 4 == 0 || a % 4 == 3) ? 1.0L : -1.0L;
            const long double ca = cj * phase * detail::binomial(f, m, a);
            for (int p = 0; p <= big_k; ++p) {
              for (int q = 0; p + q <= big_k; ++q) {
                const int w = big_k - p - q;
                const long double multinomial =
                    f[static_cast<std::size_t>(big_k)] /
                    (f[static_cast<std::size_t>(p)] * f[static_cast<std::size_t>(q)] *
                     f[static_cast<std::size_t>(w)]);
                const int r = m - a + 2 * p;
                const int s = a + 2 * q;
                const long double term = ca * multinomial;
                const std::size_t cell =
                    static_cast<std::size_t>(r) * side + static_cast<std::size_t>(s);
                value[cell] += term;
                magnitude[cell] += std::abs(term);
              }
            }
          }
        }
        Block block{static_cast<std::uint32_t>(terms_.size()), 0, 0};
        for (int part = 0; part < 2; ++part) {  // real (s even), then imaginary (s odd)
          if (part == 1) block.imaginary = static_cast<std::uint32_t>(terms_.size());
          for (int r = 0; r <= d; ++r) {
            for (int s = part; r + s <= d; s += 2) {
              const std::size_t cell =
                  static_cast<std::size_t>(r) * side + static_cast<std::size_t>(s);
              // A coefficient below a thousand long-double roundings of its contributions is
              // a cancellation to zero.
              if (!(std::abs(value[cell]) > 1e-16L * magnitude[cell])) continue;
              const int t = d - r - s;
              const auto index =
                  (static_cast<std::size_t>(r) * side + static_cast<std::size_t>(s)) * side +
                  static_cast<std::size_t>(t);
              terms_.push_back(
                  {static_cast<std::uint32_t>(index), static_cast<double>(value[cell])});
            }
          }
        }
        block.end = static_cast<std::uint32_t>(terms_.size());
        blocks_.push_back(block);
      }
    }
  }
}

inline void ZernikeBasis::moments(const GeometricMoments& geometric,
                                  std::span<std::complex<double>> out) const {
  if (geometric.order() != order_) {
    throw Error("ZernikeBasis::moments", "geometric moments",
                "have order " + std::to_string(geometric.order()) + ", the basis " +
                    std::to_string(order_));
  }
  if (out.size() != moment_count()) {
    throw Error("ZernikeBasis::moments", "output",
                "has " + std::to_string(out.size()) + " entries, needs " +
                    std::to_string(moment_count()));
  }
  const double* g = geometric.values().data();
  constexpr double prefactor = 3.0 / (4.0 * std::numbers::pi);
  std::array<std::complex<double>, max_order / 2 + 1> h{};
  std::size_t block = 0;
  for (int l = 0; l <= order_; ++l) {
    for (int m = 0; m <= l; ++m) {
      const int vs = (order_ - l) / 2 + 1;
      for (int v = 0; v < vs; ++v, ++block) {
        const Block& b = blocks_[block];
        double re = 0.0, im = 0.0;
        for (std::uint32_t t = b.begin; t < b.imaginary; ++t) {
          re += terms_[t].coefficient * g[terms_[t].index];
        }
        for (std::uint32_t t = b.imaginary; t < b.end; ++t) {
          im += terms_[t].coefficient * g[terms_[t].index];
        }
        h[static_cast<std::size_t>(v)] = {re, im};
      }
      // The expansions are of conj(e_lm) already, so Omega = 3 / (4 pi) sum_v q_nlv H_lmv.
      for (int n = l; n <= order_; n += 2) {
        const std::size_t p = invariant_index(n, l);
        std::complex<double> sum = 0.0;
        for (std::uint32_t v = 0; v < radial_counts_[p]; ++v) {
          sum += radial_[radial_offsets_[p] + v] * h[v];
        }
        out[moment_offsets_[p] + static_cast<std::size_t>(m)] = prefactor * sum;
      }
    }
  }
}

inline void ZernikeBasis::invariants(std::span<const std::complex<double>> moments,
                                     std::span<double> out) const {
  if (moments.size() != moment_count() || out.size() != invariant_count()) {
    throw Error("ZernikeBasis::invariants", "sizes",
                "need " + std::to_string(moment_count()) + " moments and " +
                    std::to_string(invariant_count()) + " outputs");
  }
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t first = moment_offsets_[p];
    double sum = std::norm(moments[first]);
    for (std::size_t m = first + 1; m < moment_offsets_[p + 1]; ++m) {
      sum += 2.0 * std::norm(moments[m]);
    }
    out[p] = std::sqrt(sum);
  }
}

/// The shared basis of `order`, built on first use and kept for the program's life; safe to
/// call from many threads. Throws `Error` for an order outside [0, 30].
inline const ZernikeBasis& zernike_basis(int order) {
  if (order < 0 || order > ZernikeBasis::max_order) {
    throw Error("zernike_basis", "order",
                "must be in [0, " + std::to_string(ZernikeBasis::max_order) + "], got " +
                    std::to_string(order));
  }
  static std::array<std::once_flag, ZernikeBasis::max_order + 1> once;
  static std::array<std::unique_ptr<const ZernikeBasis>, ZernikeBasis::max_order + 1> bases;
  const auto slot = static_cast<std::size_t>(order);
  std::call_once(once[slot], [&] { bases[slot] = std::make_unique<const ZernikeBasis>(order); });
  return *bases[slot];
}

}  // namespace graspdb
