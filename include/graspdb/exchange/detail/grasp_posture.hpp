#pragma once
/// \file
/// A `Grasp` record's plain vectors as a hand's fixed-size ones, checked against the hand.

#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/hand/hand.hpp"

namespace graspdb::detail {

/// `values` as a fixed-size vector of `N` entries; throws `Error(input, what, ...)` naming the
/// hand when the count differs.
template <int N>
Eigen::Matrix<double, N, 1> fixed_values(const std::vector<double>& values, std::string_view hand,
                                         const std::string& input, const std::string& what) {
  if (values.size() != static_cast<std::size_t>(N)) {
    throw Error(input, what,
                "has " + std::to_string(values.size()) + " values, hand '" + std::string(hand) +
                    "' has " + std::to_string(N));
  }
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) out[i] = values[static_cast<std::size_t>(i)];
  return out;
}

}  // namespace graspdb::detail
