#pragma once
// The gap between two links of a hand, for the geometry tests: the toolkit's GJK
// (collision/detail/gjk.hpp) run on the shapes' cores through their support functions, minus
// both roundings. Independent of the hand layer's own self-collision code and of the hand
// battery's `link_gap` (collision/shape_pair.hpp), which it checks.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <variant>

#include "graspdb/collision/detail/gjk.hpp"
#include "graspdb/hand/hand.hpp"

namespace graspdb::test {

/// The gap (m) between shape `a` of a link at `link_a` and shape `b` of a link at `link_b`
/// (poses in one frame): positive when apart, at most 0 when touching or overlapping, and
/// -infinity when even the cores overlap.
inline double placed_gap(const PlacedShape& a, const Pose& link_a, const PlacedShape& b,
                         const Pose& link_b) {
  return std::visit(
      [&](const auto& sa, const auto& sb) {
        const Pose pa = link_a * a.offset, pb = link_b * b.offset;
        std::uint32_t hint_a = ~std::uint32_t{0}, hint_b = ~std::uint32_t{0};
        const auto support_a = [&](const Vec3& d) -> Vec3 {
          return pa * detail::shape_core_support(sa, pa.linear().transpose() * d, hint_a);
        };
        const auto support_b = [&](const Vec3& d) -> Vec3 {
          return pb * detail::shape_core_support(sb, pb.linear().transpose() * d, hint_b);
        };
        const Vec3 start = pa * detail::shape_center(sa) - pb * detail::shape_center(sb);
        const detail::GjkResult r = detail::gjk_distance(
            support_a, support_b, start, std::numeric_limits<double>::infinity(), 0.0);
        if (r.overlap) return -std::numeric_limits<double>::infinity();
        return r.distance - detail::shape_rounding(sa) - detail::shape_rounding(sb);
      },
      a.shape, b.shape);
}

/// The smallest gap between any shape of link k and any shape of link m at `poses`.
template <HandModel H>
double link_gap(const Hand<H>& hand, const typename Hand<H>::LinkPoses& poses, int k, int m) {
  double gap = std::numeric_limits<double>::infinity();
  const auto [fk, lk] = hand.link_shapes(k);
  const auto [fm, lm] = hand.link_shapes(m);
  for (int a = fk; a < lk; ++a) {
    for (int b = fm; b < lm; ++b) {
      gap = std::min(gap, placed_gap(hand.shapes()[static_cast<std::size_t>(a)],
                                     poses[static_cast<std::size_t>(k)],
                                     hand.shapes()[static_cast<std::size_t>(b)],
                                     poses[static_cast<std::size_t>(m)]));
    }
  }
  return gap;
}

}  // namespace graspdb::test
