#pragma once
/// \file
/// The NLopt polishing stage: a local, derivative-free maximisation of a grasp's epsilon over
/// its pre-grasp (placement and eigengrasp amplitudes), each evaluation a full approach +
/// autograsp + epsilon, bounded to a small trust region around the pre-grasp. The best
/// pre-grasp seen is kept (NLopt's own result is not trusted blindly: an evaluation that
/// throws or stalls still leaves the best one), and the input is returned unchanged unless a
/// strictly better grasp was found, so polishing never lowers epsilon. A deadline bounds it:
/// no evaluation starts once the deadline has passed (NLopt is stopped from the objective),
/// and the best pre-grasp seen is only re-developed into a grasp record before it.

#include <algorithm>
#include <cmath>
#include <exception>
#include <vector>

#include <nlopt.hpp>

#include "graspdb/core/deadline.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/planner/energy.hpp"
#include "graspdb/planner/grasp.hpp"
#include "graspdb/planner/search_space.hpp"

namespace graspdb {

/// Settings of `polish_grasp`.
struct PolishOptions {
  /// Any derivative-free NLopt algorithm (LN_BOBYQA, LN_SBPLX, LN_COBYLA, LN_NELDERMEAD).
  nlopt::algorithm algorithm = nlopt::LN_BOBYQA;
  /// Objective evaluations (each an approach + autograsp + epsilon).
  int max_evaluations = 60;
  /// Trust region half-widths: translation as a fraction of the search space's half range,
  /// angles (theta, phi, alpha) in radians, amplitudes in eighths of each amplitude's range
  /// (`Hand::amplitude_range`; GraspIt!'s [-4, 4] is 8 wide, so there these are amplitudes).
  double translation = 0.02;
  double rotation = 0.1;
  double amplitude = 0.25;
};

/// The polished grasp and what it cost.
struct PolishResult {
  Grasp grasp;
  bool improved = false;
  int evaluations = 0;
};

namespace detail {

/// The stored record of a developed pre-grasp.
template <HandModel H>
Grasp grasp_record(const Hand<H>& hand, const SearchSpace<H>& space,
                   const typename SearchSpace<H>::Vector& v, const DevelopedGrasp<H>& outcome,
                   double energy) {
  Grasp g;
  g.hand = std::string(hand.name());
  const HandState<H> pre = space.state(v);
  g.pregrasp_pose = pre.pose;
  g.pregrasp_dofs.assign(pre.dofs.data(), pre.dofs.data() + pre.dofs.size());
  const auto a = SearchSpace<H>::amplitudes(v);
  g.pregrasp_eigen.assign(a.data(), a.data() + a.size());
  g.grasp_pose = outcome.closed.pose;
  g.grasp_dofs.assign(outcome.closed.dofs.data(), outcome.closed.dofs.data() + outcome.closed.dofs.size());
  g.grasp_joints.assign(outcome.closed.joints.data(),
                        outcome.closed.joints.data() + outcome.closed.joints.size());
  g.contacts = outcome.contacts;
  g.epsilon = outcome.quality.epsilon;
  g.volume = outcome.quality.volume;
  g.energy = energy;
  return g;
}

}  // namespace detail

/// Polishes `grasp` (a grasp of `hand` on `object` found in `space`), evaluating nothing
/// once `deadline` has passed. Throws `Error` for a grasp of another hand or invalid options.
template <HandModel H>
PolishResult polish_grasp(const Hand<H>& hand, const Object& object, const SearchSpace<H>& space,
                          const Grasp& grasp, const PolishOptions& options = {},
                          const Deadline& deadline = Deadline::never()) {
  using Vector = typename SearchSpace<H>::Vector;
  constexpr int dim = SearchSpace<H>::dim;
  constexpr int eigen_dim = SearchSpace<H>::eigen_dim;
  if (grasp.pregrasp_eigen.size() != static_cast<std::size_t>(eigen_dim)) {
    throw Error("polish_grasp", "pregrasp_eigen", "has " + std::to_string(grasp.pregrasp_eigen.size()) +
                                                      " amplitudes, the hand has " + std::to_string(eigen_dim));
  }
  if (options.max_evaluations < 1 || !(options.translation >= 0.0) || !(options.rotation >= 0.0) ||
      !(options.amplitude >= 0.0)) {
    throw Error("PolishOptions", "", "budget must be positive and trust regions non-negative");
  }
  PolishResult result;
  result.grasp = grasp;
  typename Hand<H>::Amplitudes a;
  for (int e = 0; e < eigen_dim; ++e) a[e] = grasp.pregrasp_eigen[static_cast<std::size_t>(e)];
  const Vector v0 = space.vector_of(grasp.pregrasp_pose, a);
  const AutograspEnergy<H> evaluate(ChildQuality::epsilon);
  HandScratch<H> scratch;

  std::vector<double> lower(dim), upper(dim), x(dim);
  for (int i = 0; i < dim; ++i) {
    const AnnealingVariable& var = space.variables()[static_cast<std::size_t>(i)];
    const double width = i < eigen_dim       ? options.amplitude * (var.upper - var.lower) / 8.0
                         : i < eigen_dim + 3 ? options.translation * space.half_range()
                                             : options.rotation;
    lower[static_cast<std::size_t>(i)] = var.circular ? v0[i] - width : std::max(var.lower, v0[i] - width);
    upper[static_cast<std::size_t>(i)] = var.circular ? v0[i] + width : std::min(var.upper, v0[i] + width);
    x[static_cast<std::size_t>(i)] = std::clamp(v0[i], lower[static_cast<std::size_t>(i)], upper[static_cast<std::size_t>(i)]);
  }
  double best = grasp.epsilon;
  Vector best_v = v0;
  bool found = false;
  const auto objective = [&](const std::vector<double>& xs) {
    if (deadline.passed()) throw nlopt::forced_stop();
    ++result.evaluations;
    Vector v;
    for (int i = 0; i < dim; ++i) v[i] = xs[static_cast<std::size_t>(i)];
    const HandState<H> s = space.state(v);
    if (in_collision(hand, s, object, scratch)) return 0.0;
    const auto outcome = evaluate.develop(hand, object, s, scratch);
    const double eps = outcome.quality.form_closure ? outcome.quality.epsilon : 0.0;
    if (eps > best) {
      best = eps;
      best_v = v;
      found = true;
    }
    return eps;
  };
  using Objective = decltype(objective);
  nlopt::opt opt(options.algorithm, static_cast<unsigned>(dim));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_maxeval(options.max_evaluations);
  opt.set_max_objective(
      [](unsigned, const double* xs, double*, void* data) {
        const auto& f = *static_cast<const Objective*>(data);
        return f(std::vector<double>(xs, xs + SearchSpace<H>::dim));
      },
      const_cast<void*>(static_cast<const void*>(&objective)));
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // Roundoff-limited or forced stops keep the best evaluation seen.
  }
  if (!found || deadline.passed()) return result;
  const auto outcome = evaluate.develop(hand, object, space.state(best_v), scratch, true);
  if (outcome.quality.form_closure && outcome.quality.epsilon > grasp.epsilon) {
    result.grasp = detail::grasp_record(hand, space, best_v, outcome, evaluate.energy(outcome.quality));
    result.improved = true;
  }
  return result;
}

}  // namespace graspdb
