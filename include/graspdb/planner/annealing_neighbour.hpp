#pragma once
/// \file
/// The neighbour step of GraspIt!'s simulated annealing (`simAnn.cpp`): Ingber's jump
/// distribution, its target-biased variant (the GuidedPlanner's children), the description
/// of one search variable, and the neighbour of one variable's value. A jump y lies in
/// [-1, 1] and moves a variable by `y max_jump`; at temperature T it is heavy-tailed and
/// concentrates near 0 as T falls (`P(|y| <= t) = ln(1 + t/T) / ln(1 + 1/T)`).
///
/// Robustness beyond GraspIt!: temperatures are clamped into [1e-300, 1e300] (NaN reads as
/// the lower end), so T -> 0 gives jumps at 0, never NaN; every rejection loop is capped
/// and then clamps, so an unreachable range or target cannot hang a search.

#include <algorithm>
#include <cmath>
#include <string>

#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"

namespace graspdb {

namespace detail {

/// Temperatures outside [1e-300, 1e300] would overflow `1/T` or lose the jump to rounding.
inline double jump_temperature_clamped(double t) noexcept {
  if (!(t >= 1e-300)) return 1e-300;  // also NaN
  return t < 1e300 ? t : 1e300;
}

/// `T ((1 + 1/T)^a - 1)` for a in [0, 1]: rises from 0 at a = 0 to 1 at a = 1. Computed as
/// `T expm1(a log1p(1/T))`, exact in both the hot (T >> 1) and the cold (T << 1) limits.
inline double jump_from_magnitude(double a, double t) noexcept {
  const double y = t * std::expm1(a * std::log1p(1.0 / t));
  return std::clamp(y, 0.0, 1.0);
}

/// The inverse of `jump_from_magnitude`: `ln(1 + y/T) / ln(1 + 1/T)` for y in [0, 1].
inline double magnitude_from_jump(double y, double t) noexcept {
  return std::clamp(std::log1p(y / t) / std::log1p(1.0 / t), 0.0, 1.0);
}

/// `v` wrapped into [lower, upper) by whole periods `upper - lower`.
inline double wrap_into(double v, double lower, double upper) noexcept {
  const double period = upper - lower;
  double w = v - lower;
  w -= period * std::floor(w / period);
  if (!(w < period)) w = 0.0;  // rounding at the top end (or w not finite)
  if (w < 0.0) w = 0.0;
  return lower + w;
}

}  // namespace detail

/// Most rejection attempts of one draw (range resampling, the biased jump's truncation);
/// after that the value is clamped. GraspIt! loops without bound.
inline constexpr int annealing_max_resamples = 64;

/// Ingber's jump for a uniform draw u in [0, 1) at jump temperature T:
/// `y = sign(u - 1/2) T ((1 + 1/T)^|2u - 1| - 1)`, in [-1, 1], odd about u = 1/2.
inline double annealing_jump(double u, double t) noexcept {
  t = detail::jump_temperature_clamped(t);
  const double s = u - 0.5;
  const double y = detail::jump_from_magnitude(std::min(std::abs(2.0 * s), 1.0), t);
  return s < 0.0 ? -y : y;
}

/// The target-biased jump (GraspIt!'s children): `c` is the offset to the target in units
/// of the variable's max jump (clipped to [-1, 1]), `confidence` in [0, 1] (clamped). The
/// magnitude variable is drawn from `N(m, 1 - confidence)` truncated to [-1, 1], with
/// `m = sign(c) ln(1 + |c|/T) / ln(1 + 1/T)` the draw that maps exactly onto c, and
/// mapped through `y = sign(u) T ((1 + 1/T)^|u| - 1)`. Confidence 1 returns c itself; c = 0
/// gives a symmetric jump. Uses two uniforms of `rng` per normal draw.
inline double annealing_biased_jump(double c, double confidence, double t, Rng& rng) noexcept {
  t = detail::jump_temperature_clamped(t);
  c = std::isnan(c) ? 0.0 : std::clamp(c, -1.0, 1.0);
  const double variance = 1.0 - (std::isnan(confidence) ? 0.0 : std::clamp(confidence, 0.0, 1.0));
  const double sd = std::sqrt(variance);
  const double m = c < 0.0 ? -detail::magnitude_from_jump(-c, t)
                            : detail::magnitude_from_jump(c, t);
  double u = m;
  if (sd > 0.0) {
    for (int attempt = 0; attempt < annealing_max_resamples; ++attempt) {
      u = rng.normal(m, sd);
      if (std::abs(u) <= 1.0) break;
    }
    u = std::clamp(u, -1.0, 1.0);
  }
  const double y = detail::jump_from_magnitude(std::abs(u), t);
  return u < 0.0 ? -y : y;
}

/// One search variable (GraspIt!'s `SearchVariable`). A neighbour moves it by `y max_jump`
/// with y an annealing jump, resampled until inside [lower, upper]; a circular variable
/// (an angle such as the approach axis' azimuth) wraps around instead, with period
/// `upper - lower`. Units are the variable's own (metres, radians, eigengrasp amplitude).
struct AnnealingVariable {
  double lower = 0.0;        ///< smallest value
  double upper = 1.0;        ///< largest value (circular: identified with `lower`)
  double max_jump = 1.0;     ///< the largest single move (y = +-1), > 0
  bool circular = false;     ///< wraps around [lower, upper) instead of resampling
  bool fixed = false;        ///< never moves (its value stays whatever it was set to)
  double confidence = 0.0;   ///< in [0, 1]: the pull toward a target (sigma^2 = 1 - confidence)

  /// Throws `graspdb::Error` ("AnnealingVariable", `name`, reason) unless the bounds are
  /// finite with lower < upper, max_jump is finite and positive, confidence in [0, 1].
  void validate(const std::string& name = "variable") const {
    auto check = [&](bool ok, const std::string& reason) {
      if (!ok) throw Error("AnnealingVariable", name, reason);
    };
    check(std::isfinite(lower) && std::isfinite(upper) && lower < upper,
          "bounds must be finite with lower < upper");
    check(std::isfinite(max_jump) && max_jump > 0.0, "max_jump must be finite and positive");
    check(confidence >= 0.0 && confidence <= 1.0, "confidence must lie in [0, 1]");
  }

  /// Whether `v` is a value this variable can hold (circular variables: any finite value,
  /// it is wrapped).
  bool admits(double v) const noexcept {
    return circular ? std::isfinite(v) : (v >= lower && v <= upper);
  }

  /// `v` brought into the range: wrapped if circular, clamped otherwise.
  double normalised(double v) const noexcept {
    return circular ? detail::wrap_into(v, lower, upper) : std::clamp(v, lower, upper);
  }

  /// The signed offset from `v` to `target`; for a circular variable the shorter way round.
  double offset(double v, double target) const noexcept {
    double d = target - v;
    if (circular) {
      const double period = upper - lower;
      d = detail::wrap_into(d, -0.5 * period, 0.5 * period);
    }
    return d;
  }
};

namespace detail {

/// `v + y max_jump` with y from `draw()`, resampled until inside the range (circular:
/// wrapped); after `annealing_max_resamples` attempts the last one is clamped.
template <class Draw>
double move_variable(const AnnealingVariable& var, double v, Draw&& draw) noexcept {
  if (var.fixed) return v;
  double w = v;
  for (int attempt = 0; attempt < annealing_max_resamples; ++attempt) {
    w = v + draw() * var.max_jump;
    if (var.circular) return wrap_into(w, var.lower, var.upper);
    if (w >= var.lower && w <= var.upper) return w;
  }
  return var.normalised(w);
}

}  // namespace detail

/// GraspIt!'s neighbour of value `v` of `var` at jump temperature T (`NBR_ADJ T_nbr`):
/// `v + y max_jump` with y = `annealing_jump(U(0,1), T)`, resampled until in range
/// (circular variables wrap). A fixed variable returns `v`.
inline double annealing_neighbour(const AnnealingVariable& var, double v, double t,
                                  Rng& rng) noexcept {
  return detail::move_variable(var, v, [&] { return annealing_jump(rng.uniform(), t); });
}

/// The neighbour biased toward `target`: as `annealing_neighbour`, with y drawn by
/// `annealing_biased_jump(clip(offset(v, target) / max_jump), var.confidence, T)`. A target
/// outside the range pulls toward the nearer bound.
inline double annealing_biased_neighbour(const AnnealingVariable& var, double v, double target,
                                         double t, Rng& rng) noexcept {
  const double c = var.offset(v, target) / var.max_jump;
  return detail::move_variable(
      var, v, [&] { return annealing_biased_jump(c, var.confidence, t, rng); });
}

}  // namespace graspdb
