#pragma once
// A database planner's result as a table and as JSON statistics, and the flags its
// subcommands share (`graspdb plan`, `graspdb experiment`, `graspdb demo`).

#include <cstdio>
#include <span>
#include <string>
#include <string_view>

#include "arguments.hpp"
#include "json.hpp"
#include "graspdb/planner/database_planner.hpp"
#include "graspdb/planner/grasp_source.hpp"

namespace graspdb::cli {

/// The `--alignment pca|all|icp` flag (default pca): PCA, all four PCA candidates, PCA + ICP.
/// It also takes each mode's `alignment_mode_name` (`pca_all_candidates`, `pca+icp`), the
/// name the JSON reports, so a reported run can be repeated with its own value.
inline AlignmentMode alignment_argument(const Arguments& args) {
  struct Choice {
    std::string_view flag_value;
    AlignmentMode mode;
  };
  static constexpr Choice choices[] = {{"pca", AlignmentMode::pca},
                                       {"all", AlignmentMode::pca_all_candidates},
                                       {"icp", AlignmentMode::pca_icp}};
  const std::string alignment = args.value("--alignment").value_or("pca");
  for (const Choice& c : choices) {
    if (alignment == c.flag_value || alignment == alignment_mode_name(c.mode)) return c.mode;
  }
  throw UsageError("--alignment must be pca, all or icp, got '" + alignment + "'");
}

/// The neighbours used (`neighbours`: name, id, distance, rank) and the run's counts and times
/// (`transfers`, `kept`, `seconds`, `preparation_seconds`, `transfer_seconds`).
inline void plan_statistics_json(JsonWriter& json, const DatabasePlanResult& r,
                                 std::span<const SourceModel> models) {
  json.key("neighbours").begin_array();
  for (const Neighbour& n : r.neighbours) {
    json.begin_object();
    json.field("name", models[n.index].name).field("id", n.id).field("distance", n.distance);
    json.field("rank", n.rank);
    json.end_object();
  }
  json.end_array();
  json.field("transfers", r.transfers).field("kept", r.kept).field("seconds", r.seconds);
  json.field("preparation_seconds", r.preparation_seconds)
      .field("transfer_seconds", r.transfer_seconds);
}

/// The neighbours on one line, then the best `limit` grasps (0: all), one per line.
inline void print_plan_table(const DatabasePlanResult& r, std::span<const SourceModel> models,
                             std::size_t limit = 0) {
  std::printf("  neighbours:");
  for (const Neighbour& n : r.neighbours) {
    std::printf(" %s (%.4g)", models[n.index].name.c_str(), n.distance);
  }
  std::printf("\n");
  if (r.grasps.empty()) return;
  std::printf("  %4s %10s %10s %8s  %-14s %6s\n", "rank", "epsilon", "volume", "contacts",
              "neighbour", "scale");
  const std::size_t shown = limit == 0 ? r.grasps.size() : std::min(limit, r.grasps.size());
  for (std::size_t i = 0; i < shown; ++i) {
    const TransferredGrasp& g = r.grasps[i];
    std::printf("  %4zu %10.6f %10.4g %8zu  %-14s %6.3g\n", i + 1, g.grasp.epsilon, g.grasp.volume,
                g.grasp.contacts.size(), g.neighbour_name.c_str(), g.scale);
  }
}

}  // namespace graspdb::cli
