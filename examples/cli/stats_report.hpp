#pragma once
// The paper's Table I for a store (`graspdb stats`, `graspdb demo`): models, scaled models,
// hands, grasps per hand and in total, jobs done and pending, time spent; as a table and as
// JSON (the keys README.md lists for `graspdb stats`). `graspdb stats` also says of every hand
// in the store whether this graspdb knows it and whether it is still the hand the store's
// digest records (`stored_hands`).

#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "json.hpp"
#include "graspdb/database/hand_digests.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/hand/registry.hpp"

namespace graspdb::cli {

/// A hand of the store, as `graspdb stats` lists it.
struct StoredHand {
  std::string name;
  std::int64_t grasps = 0;
  /// The digest the store records for it (none: a store older than version 3, an import).
  std::optional<HandDigestRecord> recorded;
  /// "current" (this graspdb's hand of that name has the recorded digest), "changed" (it has
  /// another), "unrecorded" (no digest recorded) or "unknown" (this graspdb has no hand of
  /// that name; its counts still come from the store).
  std::string status;
  /// This graspdb's digest of the hand, for a known hand.
  std::optional<std::string> digest_now;
};

/// Every hand of the store (`c.grasps_per_hand`, by name) with its digest and status.
inline std::vector<StoredHand> stored_hands(const SqliteStore& store, const SqliteStore::Counts& c) {
  std::vector<StoredHand> out;
  for (const auto& [name, grasps] : c.grasps_per_hand) {
    StoredHand h{name, grasps, recorded_hand_digest(store, name), "unknown", std::nullopt};
    if (is_hand_name(name)) {
      const HandDigestRecord now = registered_hand_digest(name);
      h.digest_now = now.digest;
      h.status = !h.recorded ? "unrecorded"
                 : h.recorded->digest == now.digest && h.recorded->dofs == now.dofs ? "current"
                                                                                     : "changed";
    }
    out.push_back(std::move(h));
  }
  return out;
}

/// The table; with `hands` (from `stored_hands`), each hand's line also gives its digest and
/// what is unusual about it.
inline void print_counts(const SqliteStore::Counts& c, const std::string& file,
                         std::span<const StoredHand> hands = {}) {
  std::printf("%s\n", file.c_str());
  std::printf("  %-24s %lld\n", "original models", static_cast<long long>(c.original_models));
  std::printf("  %-24s %lld\n", "scaled models", static_cast<long long>(c.scaled_models));
  std::printf("  %-24s %lld\n", "hands", static_cast<long long>(c.hands));
  if (hands.empty()) {
    for (const auto& [hand, n] : c.grasps_per_hand) {
      std::printf("    grasps %-17s %lld\n", hand.c_str(), static_cast<long long>(n));
    }
  }
  for (const StoredHand& h : hands) {
    std::string note;
    if (h.recorded) note += "  digest " + h.recorded->digest;
    if (h.status == "unknown") note += "  (unknown to this graspdb)";
    if (h.status == "changed") note += "  (changed since: this graspdb's hand is " + *h.digest_now + ")";
    if (h.status == "unrecorded") note += "  (no digest recorded)";
    std::printf("    grasps %-17s %lld%s\n", h.name.c_str(), static_cast<long long>(h.grasps), note.c_str());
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

/// `hand_records`: per stored hand, `name`, `grasps`, `known`, `status` (see `StoredHand`),
/// and `digest` and `dofs` when recorded, `digest_now` when known.
inline void stored_hands_json(JsonWriter& json, std::span<const StoredHand> hands) {
  json.key("hand_records").begin_array();
  for (const StoredHand& h : hands) {
    json.begin_object().field("name", h.name).field("grasps", h.grasps);
    json.field("known", h.status != "unknown").field("status", h.status);
    if (h.recorded) json.field("digest", h.recorded->digest).field("dofs", h.recorded->dofs);
    if (h.digest_now) json.field("digest_now", *h.digest_now);
    json.end_object();
  }
  json.end_array();
}

}  // namespace graspdb::cli
