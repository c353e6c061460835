#pragma once
/// \file
/// The eigengrasp planner of the CGDB (GraspIt!'s multi-threaded GuidedPlanner,
/// `src/EGPlanner/guidedPlanner.cpp`): a parent simulated annealing over pre-grasps (default
/// schedule, guided energy, states within 0.3 of the avoid list illegal) collects seeds, the
/// states whose energy crosses the seed threshold; children refine seeds with the strict
/// schedule, biased toward their seed, on the autograsp energy, into form-closure grasps; each harvested pre-grasp joins the avoid
/// list, and the parent's temperature resets when it sits on a seed it hands out.
///
/// Determinism: the parent runs in batches of `parent_steps` steps; after each batch the best
/// `children_per_batch` seeds are refined, each child seeded from the run seed and its index,
/// on `threads` threads (`parallel_map`, `core/parallel.hpp`), and their results merged in
/// child order. The grasps found
/// therefore depend on the seed and the settings, not on the thread count or on timing (only
/// where the time limit cuts a run short does the wall clock matter).
///
/// Time limit: the run ends at `time_limit` seconds after it starts or at the caller's
/// `Deadline`, whichever comes first (the CLI's deadline counts from the command's start, so
/// loading the mesh is inside the limit). The deadline is asked before every annealing step
/// of the parent and of each child (a step: up to 11 collision checks and one grasp
/// evaluation, an approach + autograsp + quality), before developing a child's best state,
/// and before every polish evaluation; once it has passed, no such unit of work starts. A run
/// therefore ends at most one unit of work per thread after its deadline (each thread
/// finishes the one it is in), plus merging and sorting what was found: milliseconds.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "graspdb/core/deadline.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/parallel.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/planner/annealing.hpp"
#include "graspdb/planner/energy.hpp"
#include "graspdb/planner/grasp.hpp"
#include "graspdb/planner/polish.hpp"
#include "graspdb/planner/search_space.hpp"

namespace graspdb {

/// Settings of `plan_eigengrasp` (defaults: the paper's and GraspIt!'s).
struct EigengraspPlannerOptions {
  /// Stop after this many form-closure grasps (the paper: 15)...
  int grasps = 15;
  /// ...or after this many seconds (the paper's cap: 20 minutes), or at the deadline given to
  /// `plan_eigengrasp`, whichever comes first.
  double time_limit = 1200.0;
  std::uint64_t seed = 0;
  /// Worker threads refining seeds (results do not depend on it).
  int threads = 1;
  /// Parent steps between harvests (GraspIt!'s checkChildren period).
  int parent_steps = 100;
  /// Seeds refined per harvest.
  int children_per_batch = 4;
  /// Steps of each child (GraspIt!: 200).
  int child_steps = 200;
  /// A parent state becomes a seed below this energy (GraspIt!'s mMinChildEnergy).
  double seed_energy = -0.1;
  /// At most this many seeds wait (GraspIt!: 20).
  int max_seeds = 20;
  /// Rejection distance between states (GraspIt!'s 0.3, `state_distance`).
  double distance = 0.3;
  /// The parent re-anneals (temperature reset) every this many steps (GraspIt!'s 70000 max
  /// steps with repeat on).
  std::int64_t parent_restart = 70000;
  /// The children's quality term (see energy.hpp; chosen by benchmarks/pipeline).
  ChildQuality child_quality = ChildQuality::epsilon;
  /// Polish every grasp found with NLopt (polish.hpp).
  bool polish = true;
  PolishOptions polish_options;
};

/// Why the planner stopped.
enum class PlannerStatus { found, time_limit };

/// Grasps and run statistics.
struct EigengraspPlannerResult {
  std::vector<Grasp> grasps;
  PlannerStatus status = PlannerStatus::found;
  /// Energy evaluations (parent and children; polish evaluations counted separately).
  std::int64_t evaluations = 0;
  std::int64_t polish_evaluations = 0;
  int seeds = 0;
  int refinements = 0;
  /// Seconds from the planner's start to its return, and those spent polishing, on the
  /// deadline's clock.
  double seconds = 0.0;
  double polish_seconds = 0.0;
  /// Mean epsilon of the grasps before and after polishing.
  double epsilon_before_polish = 0.0;
  double epsilon_after_polish = 0.0;
};

inline const char* planner_status_name(PlannerStatus s) noexcept {
  return s == PlannerStatus::found ? "found" : "time_limit";
}


namespace detail {

inline void check_eigengrasp_options(const EigengraspPlannerOptions& o) {
  if (o.grasps < 0 || !(o.time_limit >= 0.0) || o.threads < 1 || o.parent_steps < 1 ||
      o.children_per_batch < 1 || o.child_steps < 1 || o.max_seeds < 1 || !(o.distance >= 0.0)) {
    throw Error("EigengraspPlannerOptions", "", "counts must be positive, limits non-negative");
  }
}

/// The parent search: simulated annealing over pre-grasps with the default schedule on the
/// guided energy, states in collision or within `distance` of the avoid list illegal; states
/// whose energy crosses `seed_energy` become seeds (at most `max_seeds`, unique within
/// `distance`, best first). Its hand, object, space and options must outlive it.
template <HandModel H>
class ParentSearch {
 public:
  using Vector = typename SearchSpace<H>::Vector;
  struct Seed {
    Vector v;
    double energy;
  };

  // The parent starts at the origin posture, the approach frame at the centre (GraspIt! 2010
  // resets every variable to 0).
  ParentSearch(const Hand<H>& hand, const Object& object, const SearchSpace<H>& space,
               const EigengraspPlannerOptions& options)
      : hand_(hand),
        object_(object),
        space_(space),
        options_(options),
        radius_(object.max_radius()),
        energy_(hand),
        annealing_(AnnealingSchedule::graspit_default(), space.variables(), Vector::Zero(),
                   Rng::derived(options.seed, 0)()) {}

  /// `parent_steps` annealing steps, collecting seeds, fewer once `deadline` has passed;
  /// returns the energy evaluations. The parent re-anneals every `parent_restart` steps.
  std::int64_t run_batch(const Deadline& deadline) {
    const auto legal = [&](const Vector& v) {
      const HandState<H> s = space_.state(v);
      return !near_avoided(s) && !in_collision(hand_, s, object_, scratch_);
    };
    const auto energy = [&](const Vector& v) { return energy_(hand_, object_, space_.state(v), scratch_); };
    std::int64_t evaluations = 0;
    for (int step = 0; step < options_.parent_steps && !deadline.passed(); ++step) {
      const AnnealingStep r = annealing_.step(energy, legal);
      evaluations += r.energy_evaluations;
      if (r.jumped() && annealing_.energy() < options_.seed_energy) add_seed(annealing_.state(), annealing_.energy());
      if (annealing_.step_count() >= options_.parent_restart) annealing_.reset();
    }
    return evaluations;
  }

  /// Hands out the best seeds, at most `children_per_batch`: each joins the avoid list, and
  /// the parent re-anneals when it sits on one.
  std::vector<Seed> hand_out_seeds() {
    std::vector<Seed> batch;
    while (!seeds_.empty() && static_cast<int>(batch.size()) < options_.children_per_batch) {
      batch.push_back(seeds_.front());
      seeds_.erase(seeds_.begin());
      avoid_.push_back(space_.state(batch.back().v));
      if (state_distance(space_.state(annealing_.state()), avoid_.back(), radius_) < options_.distance) {
        annealing_.reset();
      }
    }
    return batch;
  }

  /// Makes `s` illegal for the parent from now on (a harvested pre-grasp).
  void avoid(const HandState<H>& s) { avoid_.push_back(s); }

  /// Seeds collected so far.
  int seeds_collected() const noexcept { return seeds_collected_; }

 private:
  bool near_avoided(const HandState<H>& s) const {
    for (const auto& a : avoid_) {
      if (state_distance(s, a, radius_) < options_.distance) return true;
    }
    return false;
  }

  void add_seed(const Vector& v, double e) {
    const auto by_energy = [](const Seed& a, const Seed& b) { return a.energy < b.energy; };
    const HandState<H> s = space_.state(v);
    for (Seed& old : seeds_) {
      if (state_distance(space_.state(old.v), s, radius_) < options_.distance) {
        if (e < old.energy) old = {v, e};
        std::sort(seeds_.begin(), seeds_.end(), by_energy);
        return;
      }
    }
    if (static_cast<int>(seeds_.size()) >= options_.max_seeds) {
      if (!(e < seeds_.back().energy)) return;
      seeds_.pop_back();
    }
    seeds_.push_back({v, e});
    ++seeds_collected_;
    std::sort(seeds_.begin(), seeds_.end(), by_energy);
  }

  const Hand<H>& hand_;
  const Object& object_;
  const SearchSpace<H>& space_;
  const EigengraspPlannerOptions& options_;
  double radius_;
  GuidedEnergy<H> energy_;
  SimulatedAnnealing<SearchSpace<H>::dim> annealing_;
  HandScratch<H> scratch_;
  std::vector<Seed> seeds_;
  std::vector<HandState<H>> avoid_;
  int seeds_collected_ = 0;
};

/// What one child found: its best state and energy, and the grasp developed there.
template <HandModel H>
struct ChildResult {
  typename SearchSpace<H>::Vector best;
  double energy = std::numeric_limits<double>::infinity();
  std::int64_t evaluations = 0;
  bool found = false;
  Grasp grasp;
};

/// The children's refinement of seeds: the strict schedule for `child_steps` steps, biased
/// toward the seed with GraspIt!'s confidence 0.65 on position and 0.5 on posture, on the
/// autograsp energy. `refine` is const and may run on many threads, each with its scratch.
template <HandModel H>
class ChildRefinement {
 public:
  using Vector = typename SearchSpace<H>::Vector;

  ChildRefinement(const Hand<H>& hand, const Object& object, const SearchSpace<H>& space,
                  const EigengraspPlannerOptions& options)
      : hand_(hand), object_(object), space_(space), energy_(options.child_quality), steps_(options.child_steps),
        variables_(space.variables()) {
    for (int i = 0; i < SearchSpace<H>::dim; ++i) {
      variables_[static_cast<std::size_t>(i)].confidence = i < SearchSpace<H>::eigen_dim ? 0.5 : 0.65;
    }
  }

  /// Refines `seed` with the annealing seeded by `rng_seed`; its best state, when its energy
  /// is negative, is developed into a grasp, kept when form closure with epsilon > 0. Once
  /// `deadline` has passed no further step starts and nothing is developed.
  ChildResult<H> refine(const Vector& seed, std::uint64_t rng_seed, HandScratch<H>& scratch,
                        const Deadline& deadline) const {
    ChildResult<H> out;
    SimulatedAnnealing<SearchSpace<H>::dim> child(AnnealingSchedule::strict(), variables_, seed, rng_seed);
    child.set_target(seed);
    const auto legal = [&](const Vector& v) { return !in_collision(hand_, space_.state(v), object_, scratch); };
    const auto energy = [&](const Vector& v) { return energy_(hand_, object_, space_.state(v), scratch); };
    for (int step = 0; step < steps_ && !deadline.passed(); ++step) {
      const AnnealingStep r = child.step(energy, legal);
      out.evaluations += r.energy_evaluations;
      if (r.energy_evaluations > 0 && r.candidate_energy < out.energy && child.energy() == r.candidate_energy) {
        out.energy = r.candidate_energy;
        out.best = child.state();
      }
    }
    if (out.energy < 0.0 && !deadline.passed()) {
      const auto outcome = energy_.develop(hand_, object_, space_.state(out.best), scratch, true);
      if (outcome.quality.form_closure && outcome.quality.epsilon > 0.0) {
        out.found = true;
        out.grasp = grasp_record(hand_, space_, out.best, outcome, out.energy);
      }
    }
    return out;
  }

 private:
  const Hand<H>& hand_;
  const Object& object_;
  const SearchSpace<H>& space_;
  AutograspEnergy<H> energy_;
  int steps_;
  typename SimulatedAnnealing<SearchSpace<H>::dim>::Variables variables_;
};

/// Merges a batch's children in child order: each found pre-grasp joins the parent's avoid
/// list, and its grasp is kept when its pre-grasp is at least `distance` from those already
/// kept, up to `grasps`.
template <HandModel H>
void merge_children(std::vector<ChildResult<H>>& children, const SearchSpace<H>& space, double radius,
                    const EigengraspPlannerOptions& options, ParentSearch<H>& parent,
                    std::vector<Grasp>& found, EigengraspPlannerResult& result) {
  for (ChildResult<H>& c : children) {
    ++result.refinements;
    result.evaluations += c.evaluations;
    if (!c.found) continue;
    const HandState<H> pre = space.state(c.best);
    bool apart = true;
    for (const Grasp& g : found) {
      HandState<H> other = pre;
      other.pose = g.pregrasp_pose;
      apart = apart && state_distance(pre, other, radius) >= options.distance;
    }
    parent.avoid(pre);
    if (apart && static_cast<int>(found.size()) < options.grasps) found.push_back(std::move(c.grasp));
  }
}

/// Polishes every grasp of `found` when `options.polish` (`polish_grasp`, which stops at
/// `deadline`; the grasps after that stay as found), and records the polish statistics and
/// the mean epsilon before and after in `result`.
template <HandModel H>
void polish_found(const Hand<H>& hand, const Object& object, const SearchSpace<H>& space,
                  const EigengraspPlannerOptions& options, const Deadline& deadline,
                  std::vector<Grasp>& found, EigengraspPlannerResult& result) {
  if (options.polish) {
    const double polish_start = deadline.now();
    double before = 0.0, after = 0.0;
    for (Grasp& g : found) {
      before += g.epsilon;
      const PolishResult p = polish_grasp(hand, object, space, g, options.polish_options, deadline);
      result.polish_evaluations += p.evaluations;
      g = p.grasp;
      after += g.epsilon;
    }
    result.polish_seconds = deadline.now() - polish_start;
    if (!found.empty()) {
      result.epsilon_before_polish = before / static_cast<double>(found.size());
      result.epsilon_after_polish = after / static_cast<double>(found.size());
    }
  } else if (!found.empty()) {
    double sum = 0.0;
    for (const Grasp& g : found) sum += g.epsilon;
    result.epsilon_before_polish = result.epsilon_after_polish = sum / static_cast<double>(found.size());
  }
}

}  // namespace detail

/// Runs the eigengrasp planner on `object` with `hand` until `options.grasps` grasps, for
/// at most `options.time_limit` seconds and not past `deadline` (see the file comment on how
/// far past it a run may end). Throws `Error` for invalid options.
template <HandModel H>
EigengraspPlannerResult plan_eigengrasp(const Hand<H>& hand, const Object& object,
                                        const EigengraspPlannerOptions& options = {},
                                        const Deadline& deadline = Deadline::never()) {
  detail::check_eigengrasp_options(options);
  const double start_time = deadline.now();
  const Deadline limit = deadline.within(options.time_limit);
  const SearchSpace<H> space(hand, object);
  detail::ParentSearch<H> parent(hand, object, space, options);
  const detail::ChildRefinement<H> children(hand, object, space, options);
  const auto hand_scratch = [] { return HandScratch<H>{}; };

  EigengraspPlannerResult result;
  std::vector<Grasp> found;
  std::uint64_t child_index = 0;
  while (static_cast<int>(found.size()) < options.grasps) {
    if (limit.passed()) {
      result.status = PlannerStatus::time_limit;
      break;
    }
    result.evaluations += parent.run_batch(limit);
    const auto batch = parent.hand_out_seeds();
    if (batch.empty()) continue;
    std::vector<std::uint64_t> child_seeds(batch.size());
    for (std::uint64_t& s : child_seeds) s = Rng::derived(options.seed, ++child_index)();
    std::vector<detail::ChildResult<H>> refined =
        parallel_map(batch.size(), options.threads, hand_scratch, [&](std::size_t i, HandScratch<H>& scratch) {
          return children.refine(batch[i].v, child_seeds[i], scratch, limit);
        });
    detail::merge_children(refined, space, object.max_radius(), options, parent, found, result);
  }
  result.seeds = parent.seeds_collected();

  detail::polish_found(hand, object, space, options, limit, found, result);
  std::stable_sort(found.begin(), found.end(), [](const Grasp& a, const Grasp& b) { return a.epsilon > b.epsilon; });
  result.grasps = std::move(found);
  result.seconds = limit.now() - start_time;
  return result;
}
}  // namespace graspdb
