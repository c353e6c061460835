#pragma once
/// \file
/// The `QualityMetric` policy: a small tag type that maps a wrench set to one number, so that
/// planners and energies can be written once for any metric. Models: `Epsilon`, `Volume`.

#include <concepts>
#include <span>
#include <string_view>

#include "graspdb/quality/epsilon.hpp"
#include "graspdb/quality/volume.hpp"

namespace graspdb {

/// A metric M provides `M::name` and a noexcept `M::evaluate(wrenches, scratch)` returning
/// a double, larger for better grasps and 0 for degenerate sets. Evaluation must be safe from
/// many threads, each with its own scratch.
template <typename M>
concept QualityMetric = requires(std::span<const Wrench> wrenches, QualityScratch& scratch) {
  { M::name } -> std::convertible_to<std::string_view>;
  { M::evaluate(wrenches, scratch) } noexcept -> std::same_as<double>;
};

/// The Ferrari-Canny epsilon, by the fast exact path (epsilon.hpp).
struct Epsilon {
  static constexpr std::string_view name = "epsilon";
  static double evaluate(std::span<const Wrench> wrenches, QualityScratch& scratch) noexcept {
    return epsilon_quality(wrenches, scratch).epsilon;
  }
};

/// The volume of the wrench space (a full Qhull hull: costly, volume.hpp).
struct Volume {
  static constexpr std::string_view name = "volume";
  static double evaluate(std::span<const Wrench> wrenches, QualityScratch&) noexcept {
    return wrench_space_volume(wrenches);
  }
};

static_assert(QualityMetric<Epsilon>);
static_assert(QualityMetric<Volume>);

}  // namespace graspdb
