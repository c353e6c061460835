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
/// on a pool of `threads` workers, and their results merged in child order. The grasps found
/// therefore depend on the seed and the settings, not on the thread count or on timing (only
/// where the time limit cuts a run short does the wall clock matter).

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <thread>
#include <vector>

#include "graspdb/core/error.hpp"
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
  /// ...or after this many seconds (the paper's cap: 20 minutes).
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
  double seconds = 0.0;
  double polish_seconds = 0.0;
  /// Mean epsilon of the grasps before and after polishing.
  double epsilon_before_polish = 0.0;
  double epsilon_after_polish = 0.0;
};

inline const char* planner_status_name(PlannerStatus s) noexcept {
  return s == PlannerStatus::found ? "found" : "time_limit";
}


/// Runs the eigengrasp planner on `object` with `hand`. Throws `Error` for invalid options.
template <HandModel H>
EigengraspPlannerResult plan_eigengrasp(const Hand<H>& hand, const Object& object,
                                        const EigengraspPlannerOptions& options = {}) {
  if (options.grasps < 0 || !(options.time_limit >= 0.0) || options.threads < 1 ||
      options.parent_steps < 1 || options.children_per_batch < 1 || options.child_steps < 1 ||
      options.max_seeds < 1 || !(options.distance >= 0.0)) {
    throw Error("EigengraspPlannerOptions", "", "counts must be positive, limits non-negative");
  }
  using Clock = std::chrono::steady_clock;
  const auto start_time = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start_time).count(); };
  const SearchSpace<H> space(hand, object);
  using Vector = typename SearchSpace<H>::Vector;
  constexpr int dim = SearchSpace<H>::dim;
  constexpr int eigen_dim = SearchSpace<H>::eigen_dim;
  const double radius = object.max_radius();
  const GuidedEnergy<H> parent_energy(hand);
  const AutograspEnergy<H> child_energy(options.child_quality);
  HandScratch<H> scratch;

  EigengraspPlannerResult result;
  std::vector<HandState<H>> avoid;
  const auto near_avoided = [&](const HandState<H>& s) {
    for (const auto& a : avoid) {
      if (state_distance(s, a, radius) < options.distance) return true;
    }
    return false;
  };

  // The parent starts at the origin posture, the approach frame at the centre (GraspIt! 2010
  // resets every variable to 0).
  Vector start = Vector::Zero();
  SimulatedAnnealing<dim> parent(AnnealingSchedule::graspit_default(), space.variables(), start,
                                 Rng::derived(options.seed, 0)());
  const auto parent_legal = [&](const Vector& v) {
    const HandState<H> s = space.state(v);
    return !near_avoided(s) && !in_collision(hand, s, object, scratch);
  };
  const auto parent_eval = [&](const Vector& v) {
    return parent_energy(hand, object, space.state(v), scratch);
  };

  struct Seed {
    Vector v;
    double energy;
  };
  std::vector<Seed> seeds;
  const auto add_seed = [&](const Vector& v, double e) {
    const HandState<H> s = space.state(v);
    for (Seed& old : seeds) {
      if (state_distance(space.state(old.v), s, radius) < options.distance) {
        if (e < old.energy) old = {v, e};
        std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.energy < b.energy; });
        return;
      }
    }
    if (static_cast<int>(seeds.size()) >= options.max_seeds) {
      if (!(e < seeds.back().energy)) return;
      seeds.pop_back();
    }
    seeds.push_back({v, e});
    ++result.seeds;
    std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.energy < b.energy; });
  };

  // Children: confidence 0.65 on position, 0.5 on posture (GraspIt!'s).
  auto child_variables = space.variables();
  for (int i = 0; i < dim; ++i) child_variables[static_cast<std::size_t>(i)].confidence = i < eigen_dim ? 0.5 : 0.65;
  struct ChildResult {
    Vector best;
    double energy = std::numeric_limits<double>::infinity();
    std::int64_t evaluations = 0;
    bool found = false;
    Grasp grasp;
  };
  std::uint64_t child_index = 0;
  std::vector<Grasp> found;

  while (static_cast<int>(found.size()) < options.grasps) {
    if (elapsed() >= options.time_limit) {
      result.status = PlannerStatus::time_limit;
      break;
    }
    for (int step = 0; step < options.parent_steps; ++step) {
      const AnnealingStep r = parent.step(parent_eval, parent_legal);
      result.evaluations += r.energy_evaluations;
      if (r.jumped() && parent.energy() < options.seed_energy) add_seed(parent.state(), parent.energy());
      if (parent.step_count() >= options.parent_restart) parent.reset();
    }
    // Hand out the best seeds.
    std::vector<Seed> batch;
    while (!seeds.empty() && static_cast<int>(batch.size()) < options.children_per_batch) {
      batch.push_back(seeds.front());
      seeds.erase(seeds.begin());
      avoid.push_back(space.state(batch.back().v));
      if (state_distance(space.state(parent.state()), avoid.back(), radius) < options.distance) parent.reset();
    }
    if (batch.empty()) continue;
    std::vector<ChildResult> children(batch.size());
    std::vector<std::uint64_t> child_seeds(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) child_seeds[i] = Rng::derived(options.seed, ++child_index)();
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      HandScratch<H> local;
      for (std::size_t i = next++; i < batch.size(); i = next++) {
        ChildResult& out = children[i];
        SimulatedAnnealing<dim> child(AnnealingSchedule::strict(), child_variables, batch[i].v,
                                      child_seeds[i]);
        child.set_target(batch[i].v);
        const auto legal = [&](const Vector& v) { return !in_collision(hand, space.state(v), object, local); };
        const auto eval = [&](const Vector& v) { return child_energy(hand, object, space.state(v), local); };
        for (int step = 0; step < options.child_steps; ++step) {
          const AnnealingStep r = child.step(eval, legal);
          out.evaluations += r.energy_evaluations;
          if (r.energy_evaluations > 0 && r.candidate_energy < out.energy && child.energy() == r.candidate_energy) {
            out.energy = r.candidate_energy;
            out.best = child.state();
          }
        }
        if (out.energy < 0.0) {
          const auto outcome = child_energy.develop(hand, object, space.state(out.best), local, true);
          if (outcome.quality.form_closure && outcome.quality.epsilon > 0.0) {
            out.found = true;
            out.grasp = detail::grasp_record(hand, space, out.best, outcome, out.energy);
          }
        }
      }
    };
    const int workers = std::min<int>(options.threads, static_cast<int>(batch.size()));
    std::vector<std::thread> pool;
    for (int t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    for (std::size_t i = 0; i < batch.size(); ++i) {
      ChildResult& c = children[i];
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
      avoid.push_back(pre);
      if (apart && static_cast<int>(found.size()) < options.grasps) found.push_back(std::move(c.grasp));
    }
  }

  if (options.polish) {
    const auto polish_start = Clock::now();
    double before = 0.0, after = 0.0;
    for (Grasp& g : found) {
      before += g.epsilon;
      const PolishResult p = polish_grasp(hand, object, space, g, options.polish_options);
      result.polish_evaluations += p.evaluations;
      g = p.grasp;
      after += g.epsilon;
    }
    result.polish_seconds = std::chrono::duration<double>(Clock::now() - polish_start).count();
    if (!found.empty()) {
      result.epsilon_before_polish = before / static_cast<double>(found.size());
      result.epsilon_after_polish = after / static_cast<double>(found.size());
    }
  } else if (!found.empty()) {
    double sum = 0.0;
    for (const Grasp& g : found) sum += g.epsilon;
    result.epsilon_before_polish = result.epsilon_after_polish = sum / static_cast<double>(found.size());
  }
  std::stable_sort(found.begin(), found.end(), [](const Grasp& a, const Grasp& b) { return a.epsilon > b.epsilon; });
  result.grasps = std::move(found);
  result.seconds = elapsed();
  return result;
}

}  // namespace graspdb
