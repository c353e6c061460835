#pragma once
/// Angles in the tests' tables: `30 * deg` radians.

#include <numbers>

namespace graspdb::test {

/// One degree in radians.
inline constexpr double deg = std::numbers::pi / 180.0;

}  // namespace graspdb::test
