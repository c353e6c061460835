#pragma once
// The paper's Table I for a store (`graspdb stats`, `graspdb demo`): models, scaled models,
// hands, grasps per hand and in total, jobs done and pending, time spent; as a table and as
// JSON (the keys README.md lists for `graspdb stats`).

#include <cstdio>
#include <string>

#include "json.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb::cli {

inline void print_counts(const SqliteStore::Counts& c, const std::string& file) {
  std::printf("%s\n", file.c_str());
  std::printf("  %-24s %lld\n", "original models", static_cast<long long>(c.original_models));
  std::printf("  %-24s %lld\n", "scaled models", static_cast<long long>(c.scaled_models));
  std::printf("  %-24s %lld\n", "hands", static_cast<long long>(c.hands));
  for (const auto& [hand, n] : c.grasps_per_hand) {
    std::printf("    grasps %-17s %lld\n", hand.c_str(), static_cast<long long>(n));
  }
  std::printf("  %-24s %lld\n", "grasps (total)", static_cast<long long>(c.grasps));
  std::printf("  %-24s %lld done, %lld pending\n", "jobs", static_cast<long long>(c.jobs_done),
              static_cast<long long>(c.jobs_pending));
  std::printf("  %-24s %.1f s (%.2f h)\n", "time spent", c.job_seconds, c.job_seconds / 3600.0);
}

inline void counts_json(JsonWriter& json, const SqliteStore::Counts& c) {
  json.field("original_models", c.original_models).field("scaled_models", c.scaled_models);
  json.key("hands").begin_array();
  for (const auto& entry : c.grasps_per_hand) json.value(entry.first);
  json.end_array();
  json.field("grasps", c.grasps);
  json.key("grasps_per_hand").begin_object();
  for (const auto& [hand, n] : c.grasps_per_hand) json.field(hand, n);
  json.end_object();
  json.field("jobs_done", c.jobs_done).field("jobs_pending", c.jobs_pending);
  json.field("job_seconds", c.job_seconds);
}

}  // namespace graspdb::cli
