#pragma once
/// \file
/// Cosines and sines of the angles 2 pi j / N, computed once per N.

#include <array>
#include <cmath>
#include <numbers>

namespace graspdb::detail {

template <int N>
struct UnitCircle {
  std::array<double, N> cos;
  std::array<double, N> sin;
};

/// The table for N directions, built on first use (thread-safe initialisation).
template <int N>
const UnitCircle<N>& unit_circle() noexcept {
  static const UnitCircle<N> table = [] {
    UnitCircle<N> t{};
    for (int j = 0; j < N; ++j) {
      const double angle = 2.0 * std::numbers::pi * j / N;
      t.cos[j] = std::cos(angle);
      t.sin[j] = std::sin(angle);
    }
    return t;
  }();
  return table;
}

}  // namespace graspdb::detail
