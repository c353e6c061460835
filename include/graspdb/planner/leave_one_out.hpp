#pragma once
/// \file
/// The leave-one-out experiment of Goldfeder et al., ICRA 2009, section V (their Fig. 3): each
/// model of a grasp database in turn is taken out (all its scaled versions) and planned for at
/// its graspable size (scale 1.0) by the database planner with each neighbour policy, and by
/// the eigengrasp planner with a fixed time budget. The measure is the epsilon of the n-th
/// best grasp, averaged over the models, for n = 1..ranks: a method that finds fewer than n
/// grasps for a model counts 0 for that model at rank n (the paper's curves fall to 0 the same
/// way), so the curves compare how many good grasps each method finds, not only the best.
///
/// Determinism: the database methods depend only on the source, the options and the seed;
/// the eigengrasp planner is seeded per model (`Rng::derived(seed, model id)`) but stops at
/// its time budget, so where the budget cuts it short its grasps depend on the machine.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/planner/database_planner.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"
#include "graspdb/planner/grasp_source.hpp"
#include "graspdb/planner/neighbour_policy.hpp"

namespace graspdb {

/// Settings of `leave_one_out`.
struct LeaveOneOutOptions {
  /// Neighbours per database plan, and the database planner's other settings (`excluded` is
  /// replaced by the held-out model; `seed` by a per-model seed from `seed`).
  DatabasePlannerOptions planner;
  /// Ranks n = 1..ranks of the curves.
  int ranks = 15;
  /// Plan for at most this many models (the first in the source's order; 0: all).
  int max_models = 0;
  std::uint64_t seed = 0;
  /// Time budget of the eigengrasp planner per model (s); 0 leaves that method out.
  double eigengrasp_seconds = 10.0;
  /// The eigengrasp planner's other settings (`grasps` = ranks, `time_limit` and `seed` are set
  /// per model).
  EigengraspPlannerOptions eigengrasp;
};

/// One method's curve.
struct MethodSummary {
  /// "zernike", "class", "unordered" or "eigengrasp".
  std::string name;
  /// Mean epsilon of the n-th best grasp (index n - 1), missing grasps counted as 0.
  std::vector<double> mean_epsilon;
  /// Mean wall and process CPU time of one plan (s), and mean grasps found.
  double mean_seconds = 0.0;
  double mean_cpu_seconds = 0.0;
  double mean_grasps = 0.0;
};

/// One held-out model's outcome.
struct HeldOutModel {
  std::int64_t id = 0;
  std::string name;
  /// Per method (the order of `LeaveOneOutResult::methods`): the epsilons found, best first,
  /// at most `ranks`; and the wall time of the plan (s).
  std::vector<std::vector<double>> epsilons;
  std::vector<double> seconds;
  /// Per method: the number of grasps found (before keeping the best `ranks`).
  std::vector<int> found;
};

struct LeaveOneOutResult {
  std::vector<MethodSummary> methods;
  std::vector<HeldOutModel> models;
};

namespace detail {

/// The scaled version closest to scale 1.0 (the graspable size), or null.
inline const SourceScale* graspable_version(const SourceModel& m) noexcept {
  const SourceScale* best = nullptr;
  for (const SourceScale& s : m.scales) {
    if (!best || std::abs(s.scale - 1.0) < std::abs(best->scale - 1.0)) best = &s;
  }
  return best;
}

}  // namespace detail

/// Runs the experiment for `hand` over `source` (see the file comment). `progress(i, n, model)`
/// is called before each held-out model (i from 0). Models without a scaled version are
/// skipped; a model without a label gets no class neighbours (0 at every rank for "class").
/// Throws `Error` for an empty source or ranks < 1, and what the planners throw.
template <HandModel H, GraspSourceWithGeometry S, class Progress>
LeaveOneOutResult leave_one_out(const Hand<H>& hand, const S& source, const LeaveOneOutOptions& options,
                                Progress&& progress) {
  if (options.ranks < 1) throw Error("LeaveOneOutOptions", "ranks", "must be at least 1");
  if (!(options.eigengrasp_seconds >= 0.0)) {
    throw Error("LeaveOneOutOptions", "eigengrasp_seconds", "must be non-negative");
  }
  const std::span<const SourceModel> models = source.models();
  if (models.empty()) throw Error("leave_one_out", "source", "has no models");
  LeaveOneOutResult result;
  for (const char* name : {"zernike", "class", "unordered", "eigengrasp"}) {
    if (std::string(name) == "eigengrasp" && options.eigengrasp_seconds == 0.0) continue;
    MethodSummary m;
    m.name = name;
    m.mean_epsilon.assign(static_cast<std::size_t>(options.ranks), 0.0);
    result.methods.push_back(std::move(m));
  }
  const std::size_t methods = result.methods.size();
  std::vector<double> cpu(methods, 0.0);
  using Clock = std::chrono::steady_clock;

  std::size_t count = models.size();
  if (options.max_models > 0) count = std::min(count, static_cast<std::size_t>(options.max_models));
  for (std::size_t i = 0; i < count; ++i) {
    const SourceModel& model = models[i];
    const SourceScale* version = detail::graspable_version(model);
    if (!version) continue;
    progress(i, count, model);
    const Object object(source.mesh(version->scaled_model_id), model.name);
    NeighbourQuery query;
    query.descriptor = model.descriptor;
    query.label = model.label;
    query.approximate_radius = version->approximate_radius;
    DatabasePlannerOptions planner = options.planner;
    planner.excluded = {model.id};
    planner.seed = Rng::derived(options.seed, static_cast<std::uint64_t>(model.id))();

    HeldOutModel out;
    out.id = model.id;
    out.name = model.name;
    const auto run = [&](std::size_t method, auto&& plan) {
      const auto wall = Clock::now();
      const std::clock_t c0 = std::clock();
      std::vector<double> eps = plan();
      cpu[method] += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      out.seconds.push_back(std::chrono::duration<double>(Clock::now() - wall).count());
      out.found.push_back(static_cast<int>(eps.size()));
      std::sort(eps.begin(), eps.end(), std::greater<>());
      if (eps.size() > static_cast<std::size_t>(options.ranks)) eps.resize(static_cast<std::size_t>(options.ranks));
      out.epsilons.push_back(std::move(eps));
    };
    const auto database = [&](const auto& policy, bool usable) {
      return [&, policy, usable] {
        std::vector<double> eps;
        if (!usable) return eps;
        for (const TransferredGrasp& g : plan_from_database(hand, object, source, query, policy, planner).grasps) {
          eps.push_back(g.grasp.epsilon);
        }
        return eps;
      };
    };
    run(0, database(ByZernike{}, query.descriptor.size() > 0));
    run(1, database(ByClass{}, !query.label.empty()));
    run(2, database(Unordered{}, true));
    if (methods == 4) {
      run(3, [&] {
        EigengraspPlannerOptions e = options.eigengrasp;
        e.grasps = options.ranks;
        e.time_limit = options.eigengrasp_seconds;
        e.seed = planner.seed;
        std::vector<double> eps;
        for (const Grasp& g : plan_eigengrasp(hand, object, e).grasps) eps.push_back(g.epsilon);
        return eps;
      });
    }
    result.models.push_back(std::move(out));
  }

  const double n = static_cast<double>(std::max<std::size_t>(result.models.size(), 1));
  for (std::size_t m = 0; m < methods; ++m) {
    MethodSummary& s = result.methods[m];
    for (const HeldOutModel& h : result.models) {
      const auto& eps = h.epsilons[m];
      for (std::size_t r = 0; r < eps.size(); ++r) s.mean_epsilon[r] += eps[r] / n;
      s.mean_seconds += h.seconds[m] / n;
      s.mean_grasps += static_cast<double>(h.found[m]) / n;
    }
    s.mean_cpu_seconds = cpu[m] / n;
  }
  return result;
}

/// As above, without progress reports.
template <HandModel H, GraspSourceWithGeometry S>
LeaveOneOutResult leave_one_out(const Hand<H>& hand, const S& source, const LeaveOneOutOptions& options = {}) {
  return leave_one_out(hand, source, options, [](std::size_t, std::size_t, const SourceModel&) {});
}

}  // namespace graspdb
