#pragma once
/// \file
/// Which scaled versions of a neighbour the database planner borrows grasps from (Goldfeder
/// et al., ICRA 2009, section IV): the largest version smaller than the new model and the
/// smallest one larger than it, by approximate radius; only one when the new model lies
/// outside the range of the versions (the smallest when it is smaller than every version, the
/// largest when it is larger). A version of exactly the model's radius counts as the smaller.

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/planner/grasp_source.hpp"

namespace graspdb {

/// The versions of `scales` bracketing `radius` (m): at most two, smaller first. `scales`
/// may come in any order. Empty only when `scales` is. Throws `Error` for a radius that is
/// not positive and finite, or a version whose radius is not.
inline std::vector<SourceScale> select_scales(std::span<const SourceScale> scales, double radius) {
  if (!(std::isfinite(radius) && radius > 0.0)) {
    throw Error("select_scales", "radius", "must be positive and finite, got " + std::to_string(radius));
  }
  const SourceScale* below = nullptr;  // largest radius <= radius
  const SourceScale* above = nullptr;  // smallest radius > radius
  for (const SourceScale& s : scales) {
    if (!(std::isfinite(s.approximate_radius) && s.approximate_radius > 0.0)) {
      throw Error("select_scales", "scaled model " + std::to_string(s.scaled_model_id),
                  "approximate radius must be positive and finite");
    }
    // Ties between versions of equal radius go to the first listed, for determinism.
    if (s.approximate_radius <= radius && (!below || s.approximate_radius > below->approximate_radius)) below = &s;
    if (s.approximate_radius > radius && (!above || s.approximate_radius < above->approximate_radius)) above = &s;
  }
  std::vector<SourceScale> out;
  if (below) out.push_back(*below);
  if (above) out.push_back(*above);
  return out;
}

}  // namespace graspdb
