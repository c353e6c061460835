#pragma once
/// \file
/// Cooling schedules of GraspIt!'s simulated annealing (Ingber's very fast annealing, as in
/// GraspIt!'s `simAnn.cpp` and `simAnnParams.cpp`). At step k the neighbour temperature is
/// `T0 exp(-YC k^(1/YDIMS))` and the acceptance temperature `T0 exp(-HC k^(1/HDIMS))`; the
/// step counter starts at K0. The named sets carry GraspIt!'s values exactly. Their energy
/// scale is GraspIt!'s: ERR_ADJ multiplies energies that were millimetre-sized for the
/// contact energy ("raw order of 1-100 mm"), so an energy in other units wants ERR_ADJ
/// rescaled to keep the same acceptance behaviour.

#include <cmath>
#include <cstdint>

#include "graspdb/core/error.hpp"

namespace graspdb {

/// The parameters of one annealing schedule (GraspIt!'s `SimAnnParams`). Plain data: build
/// one from a named set and adjust fields freely; `validate()` says whether it is usable.
struct AnnealingSchedule {
  double yc = 7.0;        ///< neighbour cooling rate YC (dimensionless)
  double hc = 7.0;        ///< acceptance cooling rate HC (dimensionless)
  double ydims = 8.0;     ///< neighbour schedule dimension YDIMS (exponent 1/YDIMS on k)
  double hdims = 8.0;     ///< acceptance schedule dimension HDIMS (exponent 1/HDIMS on k)
  double nbr_adj = 1.0;   ///< NBR_ADJ: factor from the neighbour temperature to the jump one
  double err_adj = 1e-6;  ///< ERR_ADJ: factor on energies before the acceptance test
  double t0 = 1e6;        ///< initial temperature T0
  std::int64_t k0 = 30000;  ///< K0: the step counter's start (and its value after a reset)

  /// ANNEAL_DEFAULT: the GuidedPlanner's parent search (and the default of every planner).
  static constexpr AnnealingSchedule graspit_default() noexcept {
    return {7.0, 7.0, 8.0, 8.0, 1.0, 1e-6, 1e6, 30000};
  }
  /// ANNEAL_STRICT: the GuidedPlanner's children (short, cold searches near a seed).
  static constexpr AnnealingSchedule strict() noexcept {
    return {0.72, 0.22, 2.0, 2.0, 1.0, 1.0, 10.0, 0};
  }
  /// ANNEAL_LOOP: the LoopPlanner (ANNEAL_DEFAULT starting at k = 35000).
  static constexpr AnnealingSchedule loop() noexcept {
    return {7.0, 7.0, 8.0, 8.0, 1.0, 1e-6, 1e6, 35000};
  }
  /// ANNEAL_MODIFIED.
  static constexpr AnnealingSchedule modified() noexcept {
    return {2.38, 2.38, 8.0, 8.0, 1e-3, 0.1, 1e3, 0};
  }
  /// ANNEAL_ONLINE: the OnLinePlanner.
  static constexpr AnnealingSchedule online() noexcept {
    return {0.24, 0.54, 2.0, 3.0, 1.0, 1e-2, 10.0, 100};
  }

  /// `T0 exp(-YC k^(1/YDIMS))`: GraspIt!'s neighbour temperature at step k (k >= 0).
  double neighbour_temperature(std::int64_t k) const noexcept {
    return t0 * std::exp(-yc * std::pow(static_cast<double>(k), 1.0 / ydims));
  }
  /// `NBR_ADJ T_nbr(k)`: the temperature the jump distribution is drawn at.
  double jump_temperature(std::int64_t k) const noexcept {
    return nbr_adj * neighbour_temperature(k);
  }
  /// `T0 exp(-HC k^(1/HDIMS))`: the acceptance temperature at step k (k >= 0), in units of
  /// ERR_ADJ times the energy.
  double acceptance_temperature(std::int64_t k) const noexcept {
    return t0 * std::exp(-hc * std::pow(static_cast<double>(k), 1.0 / hdims));
  }

  /// Throws `graspdb::Error` naming the first unusable field: every value finite, T0,
  /// YDIMS, HDIMS, NBR_ADJ and ERR_ADJ positive, YC and HC non-negative, K0 non-negative.
  void validate() const {
    auto check = [](bool ok, const char* field, const char* reason) {
      if (!ok) throw Error("AnnealingSchedule", field, reason);
    };
    const auto finite = [](double v) { return std::isfinite(v); };
    check(finite(yc) && yc >= 0.0, "yc", "must be finite and non-negative");
    check(finite(hc) && hc >= 0.0, "hc", "must be finite and non-negative");
    check(finite(ydims) && ydims > 0.0, "ydims", "must be finite and positive");
    check(finite(hdims) && hdims > 0.0, "hdims", "must be finite and positive");
    check(finite(nbr_adj) && nbr_adj > 0.0, "nbr_adj", "must be finite and positive");
    check(finite(err_adj) && err_adj > 0.0, "err_adj", "must be finite and positive");
    check(finite(t0) && t0 > 0.0, "t0", "must be finite and positive");
    check(k0 >= 0, "k0", "must be non-negative");
  }
};

}  // namespace graspdb
