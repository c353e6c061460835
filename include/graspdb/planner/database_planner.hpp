#pragma once
/// \file
/// The database-backed grasp planner (Goldfeder et al., ICRA 2009, Algorithm 1): a new model
/// borrows the pre-grasps stored for its nearest neighbours in a grasp database. For each
/// neighbour (chosen by a `NeighbourPolicy`), each of its scaled versions around the model's
/// size (`select_scales`) and each pre-grasp stored for the hand: transform the pre-grasp into
/// the model's frame (`shape/alignment.hpp`: PCA, centres of mass co-located; optionally all
/// four proper candidates, or ICP-refined), place the hand at the pre-grasp's pose and DOFs,
/// back the hand off along its approach direction until the palm is free, open each finger
/// until it is free, approach until contact, close (autograsp), and keep the grasp when it is
/// form closure with epsilon > tau. Grasps are read only through the `GraspSource` concept,
/// so the planner never includes a store.
///
/// One deviation, for robustness: a finger that cannot open free (it starts deep inside the
/// model) would make the approach start in collision; the whole hand then backs off until it
/// is free before approaching.
///
/// Parallelism and determinism: neighbours, alignments and stored grasps are gathered on the
/// calling thread; the transfers (independent of each other) run on `threads` threads
/// (`parallel_map`, `core/parallel.hpp`), each with its own `HandScratch`, their results in
/// transfer order; the kept grasps are then sorted by epsilon, ties by transfer order. The
/// grasps returned are therefore the same at any thread count (only the timings differ).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/parallel.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/develop_grasp.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/planner/grasp.hpp"
#include "graspdb/planner/grasp_source.hpp"
#include "graspdb/planner/neighbour_policy.hpp"
#include "graspdb/planner/scale_selection.hpp"
#include "graspdb/shape/alignment.hpp"
#include "graspdb/shape/icp.hpp"

namespace graspdb {

/// How a neighbour's grasps are brought into the model's frame.
enum class AlignmentMode {
  /// The PCA alignment with the axis signs of the third-moment rule (one transfer per grasp).
  pca,
  /// All four proper PCA alignments (axis sign flips of determinant +1): four transfers per
  /// grasp, each kept on its own merit.
  pca_all_candidates,
  /// The four PCA candidates' best fit refined by rotation-only ICP (`shape/icp.hpp`); needs a
  /// `GraspSourceWithGeometry`.
  pca_icp,
};

/// The CLI's names of the alignment modes.
inline const char* alignment_mode_name(AlignmentMode m) noexcept {
  switch (m) {
    case AlignmentMode::pca: return "pca";
    case AlignmentMode::pca_all_candidates: return "pca_all_candidates";
    case AlignmentMode::pca_icp: return "pca+icp";
  }
  return "pca";
}

/// Settings of `plan_from_database` (defaults: the paper's).
struct DatabasePlannerOptions {
  /// Neighbours to borrow from.
  int k = 5;
  /// Keep grasps with epsilon above this (0: any form-closure grasp).
  double tau = 0.0;
  /// Workers for the transfers (results do not depend on it).
  int threads = 1;
  /// Seed of the neighbour policy (and of ICP's surface sampling).
  std::uint64_t seed = 0;
  AlignmentMode alignment = AlignmentMode::pca;
  /// At most this many stored grasps per neighbour, taken alternately from its selected
  /// scaled versions, each in the source's order (0: all).
  int max_grasps_per_neighbour = 0;
  /// Model ids never used as neighbours (the leave-one-out experiment's own model).
  std::vector<std::int64_t> excluded;
  /// The farthest the hand backs off (m); 0: 2 x the model's maximum radius + 5 cm.
  double back_off_distance = 0.0;
  /// The farthest the hand then approaches (m) beyond the distance it backed off; 0: the
  /// model's maximum radius.
  double approach_margin = 0.0;
  /// Return at most this many grasps, the best by epsilon (0: every grasp kept).
  int max_results = 0;
  /// Compute the volume quality of the grasps returned (a Qhull hull each: about 7 ms, ten
  /// times the rest of a transfer, so it is done after ranking, for the returned grasps only);
  /// false leaves it 0 (the experiment ranks by epsilon alone).
  bool volume = true;
  IcpOptions icp;
  HandMotionOptions motion;
  AutograspOptions autograsp;
};

/// A grasp the database planner found, and where it came from.
struct TransferredGrasp {
  /// The grasp on the new model. `pregrasp_pose`/`pregrasp_dofs` are the hand after backing
  /// off and opening (before the approach); `pregrasp_eigen` the neighbour's stored amplitudes;
  /// `energy` is 0 (no search energy).
  Grasp grasp;
  /// The neighbour: model id, name, rank in the policy's order.
  std::int64_t neighbour_id = 0;
  std::string neighbour_name;
  int neighbour_rank = 0;
  /// The scaled version the pre-grasp was stored on.
  std::int64_t scaled_model_id = 0;
  double scale = 1.0;
  /// Index of the pre-grasp in `source.grasps(scaled_model_id, hand)`.
  std::size_t source_grasp = 0;
  /// Which PCA candidate aligned it (0..3; the ICP start for `pca_icp`).
  int alignment_candidate = 0;
  /// The stored grasp's epsilon on the neighbour.
  double source_epsilon = 0.0;
  /// Wall time of this transfer (s).
  double seconds = 0.0;
};

/// The grasps found and the run's statistics.
struct DatabasePlanResult {
  /// Kept grasps, epsilon descending (ties in transfer order), at most `max_results`.
  std::vector<TransferredGrasp> grasps;
  /// The neighbours used, in the policy's order.
  std::vector<Neighbour> neighbours;
  /// Pre-grasps transferred (tried), and how many gave a grasp above tau (before `max_results`).
  int transfers = 0;
  int kept = 0;
  /// Wall time of the whole call, of neighbour selection plus alignment plus reading the
  /// grasps (calling thread), and the summed wall time of the transfers and volumes on all
  /// workers (s).
  double seconds = 0.0;
  double preparation_seconds = 0.0;
  double transfer_seconds = 0.0;
};

namespace detail {

/// One pre-grasp to transfer: a stored grasp mapped into the model's frame.
struct TransferTask {
  Pose pose = Pose::Identity();
  std::vector<double> dofs;
  std::size_t neighbour = 0;  // index into result.neighbours
  std::int64_t scaled_model_id = 0;
  double scale = 1.0;
  std::size_t source_grasp = 0;
  int candidate = 0;
  std::vector<double> eigen;  // the stored pre-grasp's amplitudes
  double source_epsilon = 0.0;
};

inline void check_database_options(const DatabasePlannerOptions& o) {
  if (o.k < 1) throw Error("DatabasePlannerOptions", "k", "must be at least 1");
  if (o.threads < 1) throw Error("DatabasePlannerOptions", "threads", "must be at least 1");
  if (!std::isfinite(o.tau)) throw Error("DatabasePlannerOptions", "tau", "must be finite");
  if (o.max_grasps_per_neighbour < 0 || o.max_results < 0) {
    throw Error("DatabasePlannerOptions", "max_grasps_per_neighbour/max_results", "must be non-negative");
  }
  if (!(std::isfinite(o.back_off_distance) && o.back_off_distance >= 0.0) ||
      !(std::isfinite(o.approach_margin) && o.approach_margin >= 0.0)) {
    throw Error("DatabasePlannerOptions", "back_off_distance/approach_margin", "must be finite and non-negative");
  }
}

template <HandModel H>
void check_stored_grasp(const Hand<H>& hand, const Grasp& g, std::int64_t scaled_model_id, std::size_t i) {
  const std::string where = "scaled model " + std::to_string(scaled_model_id) + ", grasp " + std::to_string(i);
  if (g.hand != hand.name()) {
    throw Error("grasp source", where,
                "is a grasp of hand '" + g.hand + "', asked for '" + std::string(hand.name()) + "'");
  }
  if (g.pregrasp_dofs.size() != static_cast<std::size_t>(Hand<H>::dof)) {
    throw Error("grasp source", where,
                "has " + std::to_string(g.pregrasp_dofs.size()) + " pre-grasp DOFs, the hand " +
                    std::to_string(Hand<H>::dof));
  }
  if (!g.pregrasp_pose.matrix().allFinite()) throw Error("grasp source", where, "pre-grasp pose is NaN or infinite");
  for (const double d : g.pregrasp_dofs) {
    if (!std::isfinite(d)) throw Error("grasp source", where, "pre-grasp DOF is NaN or infinite");
  }
}

/// Algorithm 1's inner loop for one pre-grasp: back off, open, approach, close, rate.
template <HandModel H>
std::optional<TransferredGrasp> transfer_grasp(const Hand<H>& hand, const Object& object,
                                               const TransferTask& task,
                                               const DatabasePlannerOptions& options,
                                               HandScratch<H>& scratch) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  typename Hand<H>::Dofs dofs;
  for (int d = 0; d < Hand<H>::dof; ++d) dofs[d] = task.dofs[static_cast<std::size_t>(d)];
  const HandState<H> placed = HandState<H>::at(hand, task.pose, dofs);
  const double back = options.back_off_distance > 0.0 ? options.back_off_distance
                                                      : 2.0 * object.max_radius() + 0.05;
  const auto palm = back_off_until_free(hand, placed, object, back, scratch, {true, false}, options.motion);
  if (!palm.free) return std::nullopt;
  auto opened = open_until_free(hand, palm.state, object, scratch, options.motion);
  double backed = palm.distance;
  if (!opened.free) {
    const auto whole = back_off_until_free(hand, opened.state, object, back, scratch, {false, false}, options.motion);
    if (!whole.free) return std::nullopt;
    opened.state = whole.state;
    backed += whole.distance;
  }
  const double margin = options.approach_margin > 0.0 ? options.approach_margin : object.max_radius();
  DevelopOptions develop;
  develop.approach_distance = backed + margin;
  develop.close_at = CloseAt::contact_else_stop;
  develop.motion = options.motion;
  develop.autograsp = options.autograsp;
  develop.volume = VolumePolicy::skip;
  DevelopedGrasp<H> developed = develop_grasp(hand, opened.state, object, scratch, develop);
  const GraspQuality& q = developed.quality;
  if (developed.status != DevelopStatus::ok || !q.form_closure || !(q.epsilon > options.tau)) return std::nullopt;

  TransferredGrasp out;
  Grasp& g = out.grasp;
  g.hand = std::string(hand.name());
  g.pregrasp_pose = opened.state.pose;
  g.pregrasp_dofs.assign(opened.state.dofs.data(), opened.state.dofs.data() + Hand<H>::dof);
  g.pregrasp_eigen = task.eigen;
  const HandState<H>& closed = developed.closed;
  g.grasp_pose = closed.pose;
  g.grasp_dofs.assign(closed.dofs.data(), closed.dofs.data() + Hand<H>::dof);
  g.grasp_joints.assign(closed.joints.data(), closed.joints.data() + Hand<H>::joint_count);
  g.contacts = std::move(developed.contacts);
  g.epsilon = q.epsilon;
  g.volume = q.volume;
  g.energy = 0.0;
  out.scaled_model_id = task.scaled_model_id;
  out.scale = task.scale;
  out.source_grasp = task.source_grasp;
  out.alignment_candidate = task.candidate;
  out.source_epsilon = task.source_epsilon;
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

/// Throws `Error` for invalid options, an empty source or a query radius not positive and finite.
inline void check_plan_inputs(std::span<const SourceModel> models, const NeighbourQuery& query,
                              const DatabasePlannerOptions& options) {
  check_database_options(options);
  if (models.empty()) throw Error("database planner", "source", "has no models");
  if (!(std::isfinite(query.approximate_radius) && query.approximate_radius > 0.0)) {
    throw Error("database planner", "query", "approximate radius must be positive and finite");
  }
}

/// The poses that bring neighbour `m`'s frame onto the model's under `options.alignment`, each
/// with the PCA candidate it came from. `versions` are the neighbour's selected scaled versions:
/// ICP refines against the one nearest the model's size, scaled to it for the matching.
template <GraspSource S>
std::vector<std::pair<Pose, int>> neighbour_alignments(const S& source, const SourceModel& m,
                                                       std::span<const SourceScale> versions,
                                                       const Object& object, const AlignmentFrame& model_frame,
                                                       const NeighbourQuery& query,
                                                       const DatabasePlannerOptions& options) {
  const AlignmentFrame frame{m.center_of_mass, m.principal_axes};
  std::vector<std::pair<Pose, int>> alignments;
  if (options.alignment == AlignmentMode::pca) {
    alignments.emplace_back(pca_alignment(model_frame, frame, 0), 0);
  } else if (options.alignment == AlignmentMode::pca_all_candidates) {
    for (int c = 0; c < 4; ++c) alignments.emplace_back(pca_alignment(model_frame, frame, c), c);
  } else {
    if constexpr (GraspSourceWithGeometry<S>) {
      const SourceScale* nearest = &versions.front();
      for (const SourceScale& v : versions) {
        if (std::abs(std::log(v.approximate_radius / query.approximate_radius)) <
            std::abs(std::log(nearest->approximate_radius / query.approximate_radius))) {
          nearest = &v;
        }
      }
      const auto starts = pca_alignment_candidates(model_frame, frame);
      IcpOptions icp = options.icp;
      icp.seed = Rng::derived(options.seed, static_cast<std::uint64_t>(m.id))();
      const IcpResult r = refine_alignment_icp(source.mesh(nearest->scaled_model_id), object, starts,
                                               query.approximate_radius / nearest->approximate_radius, icp);
      alignments.emplace_back(r.alignment, r.start);
    } else {
      throw Error("database planner", "alignment", "pca+icp needs a grasp source with geometry (mesh())");
    }
  }
  return alignments;
}

/// The grasps `source` stores for the hand on each of `versions`, checked (`check_stored_grasp`).
template <HandModel H, GraspSource S>
std::vector<std::vector<Grasp>> stored_grasps(const Hand<H>& hand, const S& source,
                                              std::span<const SourceScale> versions) {
  std::vector<std::vector<Grasp>> stored;
  for (const SourceScale& v : versions) {
    stored.push_back(source.grasps(v.scaled_model_id, std::string(hand.name())));
    for (std::size_t i = 0; i < stored.back().size(); ++i) check_stored_grasp(hand, stored.back()[i], v.scaled_model_id, i);
  }
  return stored;
}

/// Appends neighbour `neighbour`'s transfers to `tasks`: up to `cap` stored grasps taken
/// alternately from each version (`stored[v]` of `versions[v]`), each in every alignment.
inline void append_transfers(std::vector<TransferTask>& tasks, std::size_t neighbour,
                             std::span<const SourceScale> versions, const std::vector<std::vector<Grasp>>& stored,
                             std::span<const std::pair<Pose, int>> alignments, std::size_t cap) {
  std::size_t taken = 0;
  for (std::size_t i = 0; taken < cap; ++i) {
    bool any = false;
    for (std::size_t v = 0; v < versions.size() && taken < cap; ++v) {
      const std::vector<Grasp>& list = stored[v];
      if (i >= list.size()) continue;
      any = true;
      ++taken;
      for (const auto& [alignment, candidate] : alignments) {
        TransferTask t;
        t.pose = alignment * list[i].pregrasp_pose;
        t.dofs = list[i].pregrasp_dofs;
        t.neighbour = neighbour;
        t.scaled_model_id = versions[v].scaled_model_id;
        t.scale = versions[v].scale;
        t.source_grasp = i;
        t.candidate = candidate;
        t.eigen = list[i].pregrasp_eigen;
        t.source_epsilon = list[i].epsilon;
        tasks.push_back(std::move(t));
      }
    }
    if (!any) break;
  }
}

/// Every transfer of the plan, neighbour by neighbour in the policy's order (`neighbours` index
/// `models`, the source's; each task copies what it needs of its stored grasp).
template <HandModel H, GraspSource S>
std::vector<TransferTask> gather_transfers(const Hand<H>& hand, const Object& object, const S& source,
                                           std::span<const SourceModel> models, const NeighbourQuery& query,
                                           std::span<const Neighbour> neighbours,
                                           const DatabasePlannerOptions& options) {
  const AlignmentFrame model_frame = alignment_frame(object);
  const std::size_t cap = options.max_grasps_per_neighbour > 0
                              ? static_cast<std::size_t>(options.max_grasps_per_neighbour)
                              : std::numeric_limits<std::size_t>::max();
  std::vector<TransferTask> tasks;
  for (std::size_t n = 0; n < neighbours.size(); ++n) {
    const SourceModel& m = models[neighbours[n].index];
    const std::vector<SourceScale> versions = select_scales(m.scales, query.approximate_radius);
    if (versions.empty()) continue;
    const auto alignments = neighbour_alignments(source, m, versions, object, model_frame, query, options);
    append_transfers(tasks, n, versions, stored_grasps(hand, source, versions), alignments, cap);
  }
  return tasks;
}

/// One transfer's outcome and its wall time (s).
struct TimedTransfer {
  std::optional<TransferredGrasp> grasp;
  double seconds = 0.0;
};

/// The transfers that kept a grasp, in transfer order, with their neighbour's id, name and rank.
inline std::vector<TransferredGrasp> kept_grasps(std::vector<TimedTransfer>& transfers,
                                                 std::span<const TransferTask> tasks,
                                                 std::span<const Neighbour> neighbours,
                                                 std::span<const SourceModel> models) {
  std::vector<TransferredGrasp> kept;
  for (std::size_t i = 0; i < transfers.size(); ++i) {
    if (!transfers[i].grasp) continue;
    TransferredGrasp g = std::move(*transfers[i].grasp);
    const Neighbour& n = neighbours[tasks[i].neighbour];
    g.neighbour_id = n.id;
    g.neighbour_name = models[n.index].name;
    g.neighbour_rank = n.rank;
    kept.push_back(std::move(g));
  }
  return kept;
}

/// Sorts `grasps` by epsilon, descending (ties keep their order), and keeps the first
/// `max_results` (0: all).
inline void rank_by_epsilon(std::vector<TransferredGrasp>& grasps, int max_results) {
  std::stable_sort(grasps.begin(), grasps.end(),
                   [](const TransferredGrasp& a, const TransferredGrasp& b) { return a.grasp.epsilon > b.grasp.epsilon; });
  if (max_results > 0 && grasps.size() > static_cast<std::size_t>(max_results)) {
    grasps.resize(static_cast<std::size_t>(max_results));
  }
}

}  // namespace detail

/// Plans grasps of `object` (the new model, its own frame) for `hand` from the grasps `source`
/// stores for its neighbours under `policy` (Algorithm 1; see the file comment). `query`
/// describes the object to the policy (descriptor, label, approximate radius: the radius
/// also picks the scaled versions). Throws `Error` for an empty source, invalid options, a
/// stored grasp of another hand or with NaN pose/DOFs, a neighbour frame that is not a proper
/// rotation, or `pca_icp` on a source without geometry.
template <HandModel H, GraspSource S, NeighbourPolicy P>
DatabasePlanResult plan_from_database(const Hand<H>& hand, const Object& object, const S& source,
                                      const NeighbourQuery& query, const P& policy,
                                      const DatabasePlannerOptions& options = {}) {
  using Clock = std::chrono::steady_clock;
  const auto start_time = Clock::now();
  const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const std::span<const SourceModel> models = source.models();
  detail::check_plan_inputs(models, query, options);

  DatabasePlanResult result;
  result.neighbours = policy.select(models, query, static_cast<std::size_t>(options.k), options.excluded, options.seed);
  const std::vector<detail::TransferTask> tasks =
      detail::gather_transfers(hand, object, source, models, query, result.neighbours, options);
  result.preparation_seconds = since(start_time);

  result.transfers = static_cast<int>(tasks.size());
  const auto hand_scratch = [] { return HandScratch<H>{}; };
  std::vector<detail::TimedTransfer> transfers =
      parallel_map(tasks.size(), options.threads, hand_scratch, [&](std::size_t i, HandScratch<H>& scratch) {
        const auto t0 = Clock::now();
        std::optional<TransferredGrasp> g = detail::transfer_grasp(hand, object, tasks[i], options, scratch);
        return detail::TimedTransfer{std::move(g), since(t0)};
      });
  for (const detail::TimedTransfer& t : transfers) result.transfer_seconds += t.seconds;
  result.grasps = detail::kept_grasps(transfers, tasks, result.neighbours, models);
  result.kept = static_cast<int>(result.grasps.size());
  detail::rank_by_epsilon(result.grasps, options.max_results);

  if (options.volume) {
    const auto volumes =
        parallel_map(result.grasps.size(), options.threads, hand_scratch, [&](std::size_t i, HandScratch<H>& scratch) {
          const auto t0 = Clock::now();
          const Grasp& g = result.grasps[i].grasp;
          const double volume =
              hand_grasp_quality(hand, object, g.contacts, scratch, VolumePolicy::if_form_closure).volume;
          return std::pair{volume, since(t0)};
        });
    for (std::size_t i = 0; i < volumes.size(); ++i) {
      result.grasps[i].grasp.volume = volumes[i].first;
      result.transfer_seconds += volumes[i].second;
    }
  }
  result.seconds = since(start_time);
  return result;
}

}  // namespace graspdb
