#pragma once
/// \file
/// The simulated-annealing engine (GraspIt!'s `SimAnn::iterate`) over N search variables.
/// One step proposes a neighbour of the current state (up to 11 tries to find a legal one),
/// evaluates its energy and accepts it with probability 1 if it is lower, else
/// `exp((ERR_ADJ E_old - ERR_ADJ E_new) / T_acc(k))`. The step counter k starts at K0 and
/// advances on every step that found a legal neighbour. Energy and legality are callables
/// (templates: no virtual calls); a step allocates nothing. Seeded: one seed, one trajectory.
/// Not thread-safe; give each search its own engine.

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/planner/annealing_neighbour.hpp"
#include "graspdb/planner/annealing_schedule.hpp"

namespace graspdb {

/// What one annealing step did (GraspIt!'s JUMP / KEEP / FAIL).
enum class AnnealingOutcome {
  jump,  ///< the candidate was accepted and is now the current state
  keep,  ///< a legal candidate was evaluated and rejected
  fail,  ///< no legal candidate in `max_attempts` tries; k did not advance
};

/// The report of one step.
struct AnnealingStep {
  AnnealingOutcome outcome = AnnealingOutcome::fail;
  /// The candidate's energy (NaN on `fail`); the current energy is the engine's `energy()`.
  double candidate_energy = std::numeric_limits<double>::quiet_NaN();
  int legality_checks = 0;     ///< calls of the legality callable (1 to `max_attempts`)
  int energy_evaluations = 0;  ///< calls of the energy callable (0 or 1)

  bool jumped() const noexcept { return outcome == AnnealingOutcome::jump; }
};

/// Simulated annealing over the state `Eigen::Matrix<double, N, 1>`, one entry per
/// `AnnealingVariable`. Holds the schedule, the variables, the current state and energy,
/// the step counter, an optional per-variable target (biased neighbours) and its `Rng`.
template <int N>
class SimulatedAnnealing {
  static_assert(N > 0, "SimulatedAnnealing needs at least one variable");

 public:
  using State = Eigen::Matrix<double, N, 1>;
  using Variables = std::array<AnnealingVariable, N>;

  /// Tries per step to find a legal neighbour (GraspIt!'s `attempts <= 10`).
  static constexpr int max_attempts = 11;

  /// Starts at `start` (circular variables wrapped into range) with energy `start_energy`;
  /// the default +infinity means "not evaluated", so the first legal candidate with a finite
  /// energy is accepted. Throws `graspdb::Error` for an invalid schedule or variable, or a
  /// start value outside its variable's range.
  SimulatedAnnealing(const AnnealingSchedule& schedule, const Variables& variables,
                     const State& start, std::uint64_t seed,
                     double start_energy = std::numeric_limits<double>::infinity())
      : schedule_(schedule), variables_(variables), rng_(seed), k_(schedule.k0) {
    schedule_.validate();
    for (int i = 0; i < N; ++i) variables_[i].validate("variable " + std::to_string(i));
    set_state(start, start_energy);
    target_.setZero();
    has_target_.fill(false);
  }

  /// One annealing step. `legal(const State&) -> bool` is asked of each candidate (up to
  /// `max_attempts`); `energy(const State&) -> double` only of the legal one. A NaN energy
  /// is never accepted. Exceptions from the callables propagate and leave the engine's
  /// state, energy and k unchanged.
  template <class Energy, class Legal>
    requires std::invocable<Energy&, const State&> && std::invocable<Legal&, const State&>
  AnnealingStep step(Energy&& energy, Legal&& legal) {
    AnnealingStep report;
    const double t_jump = schedule_.jump_temperature(k_);
    bool found = false;
    while (!found && report.legality_checks < max_attempts) {
      propose(t_jump);
      ++report.legality_checks;
      found = static_cast<bool>(legal(std::as_const(candidate_)));
    }
    if (!found) return report;

    const double e = static_cast<double>(energy(std::as_const(candidate_)));
    report.energy_evaluations = 1;
    report.candidate_energy = e;
    bool accept = e < energy_;
    if (!accept) {
      const double gain = schedule_.err_adj * energy_ - schedule_.err_adj * e;
      if (gain >= 0.0) {
        accept = true;  // equal energies: P = exp(0) = 1 > U(0, 1)
      } else if (gain < 0.0) {  // NaN falls through: rejected
        const double p = std::exp(gain / schedule_.acceptance_temperature(k_));
        accept = p > rng_.uniform();
      }
    }
    if (accept) {
      state_ = candidate_;
      energy_ = e;
    }
    report.outcome = accept ? AnnealingOutcome::jump : AnnealingOutcome::keep;
    ++k_;
    return report;
  }

  /// One step with every state legal.
  template <class Energy>
    requires std::invocable<Energy&, const State&>
  AnnealingStep step(Energy&& energy) {
    return step(std::forward<Energy>(energy), [](const State&) noexcept { return true; });
  }

  /// Puts k back to K0: the temperatures return to their starting values (the
  /// GuidedPlanner's parent reset). State, energy, target and generator are kept.
  void reset() noexcept { k_ = schedule_.k0; }

  /// Moves the search to `state` with energy `energy` (k unchanged). Throws
  /// `graspdb::Error` if a non-circular value lies outside its range or any is not finite.
  void set_state(const State& state, double energy) {
    for (int i = 0; i < N; ++i) {
      if (!variables_[i].admits(state[i])) {
        throw Error("SimulatedAnnealing", "variable " + std::to_string(i),
                    "state value " + std::to_string(state[i]) + " outside [" +
                        std::to_string(variables_[i].lower) + ", " +
                        std::to_string(variables_[i].upper) + "]");
      }
      state_[i] = variables_[i].normalised(state[i]);
    }
    energy_ = energy;
    candidate_ = state_;
  }

  /// Biases every variable's neighbour toward `target` (GraspIt!'s target state: each
  /// variable pulled with its own `confidence`). Throws `graspdb::Error` for a non-finite
  /// value.
  void set_target(const State& target) {
    for (int i = 0; i < N; ++i) set_target(i, target[i]);
  }

  /// Biases variable `i` toward `value`. Throws `graspdb::Error` for a bad index or a
  /// non-finite value.
  void set_target(int i, double value) {
    if (i < 0 || i >= N) {
      throw Error("SimulatedAnnealing", "target", "variable index " + std::to_string(i) +
                                                      " outside [0, " + std::to_string(N) + ")");
    }
    if (!std::isfinite(value)) {
      throw Error("SimulatedAnnealing", "variable " + std::to_string(i),
                  "target value is not finite");
    }
    target_[i] = value;
    has_target_[i] = true;
  }

  /// Removes every target: plain (unbiased) neighbours again.
  void clear_target() noexcept { has_target_.fill(false); }

  /// Whether variable `i` (in [0, N)) is biased toward a target.
  bool has_target(int i) const noexcept { return has_target_[i]; }
  /// The target values (meaningful where `has_target`).
  const State& target() const noexcept { return target_; }

  /// The current state.
  const State& state() const noexcept { return state_; }
  /// The current state's energy.
  double energy() const noexcept { return energy_; }
  /// The step counter k (starts at K0; failed steps do not advance it).
  std::int64_t step_count() const noexcept { return k_; }
  /// The jump temperature `NBR_ADJ T_nbr(k)` the next step draws at.
  double jump_temperature() const noexcept { return schedule_.jump_temperature(k_); }
  /// The acceptance temperature `T_acc(k)` of the next step.
  double acceptance_temperature() const noexcept { return schedule_.acceptance_temperature(k_); }

  const AnnealingSchedule& schedule() const noexcept { return schedule_; }
  const Variables& variables() const noexcept { return variables_; }
  /// The engine's generator (for reseeding, or drawing in step with it).
  Rng& rng() noexcept { return rng_; }

 private:
  /// Writes a neighbour of the current state into `candidate_`.
  void propose(double t_jump) noexcept {
    for (int i = 0; i < N; ++i) {
      const AnnealingVariable& var = variables_[i];
      candidate_[i] = has_target_[i]
                          ? annealing_biased_neighbour(var, state_[i], target_[i], t_jump, rng_)
                          : annealing_neighbour(var, state_[i], t_jump, rng_);
    }
  }

  AnnealingSchedule schedule_;
  Variables variables_;
  Rng rng_;
  std::int64_t k_;
  State state_;
  State candidate_;
  double energy_ = std::numeric_limits<double>::infinity();
  State target_;
  std::array<bool, N> has_target_{};
};

}  // namespace graspdb
