#pragma once
/// \file
/// The hand digests a database records (`hand_digest` table, schema version 3) and a build
/// checks: a database's grasps are those of the hands they were planned with, and a hand of
/// a given name may change between two runs (a hand policy regenerated from an edited URDF,
/// an edited table). `build_database` records the digest (`hand/hand_digest.hpp`) of each
/// hand it stores jobs for, and a resumed build whose hand's digest differs from the recorded
/// one is refused before any job runs, so one name never holds the grasps of two hands. A hand
/// stored without a digest (a store older than version 3, an import, a CGDB's) takes the
/// digest of the hand as it is at its next build.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "graspdb/core/error.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/hand/hand_digest.hpp"
#include "graspdb/hand/registry.hpp"

namespace graspdb {

/// The digest record (hand id 0) of the registered hand `name`: its `hand_digest_text` and
/// DOF count. Throws `Error` for an unknown hand.
inline HandDigestRecord registered_hand_digest(std::string_view name) {
  return with_hand(name, [](const auto& hand) {
    return HandDigestRecord{0, hand_digest_text(hand), hand.dof};
  });
}

/// The digest `store` records for the hand `name`, if the hand and a digest are stored.
inline std::optional<HandDigestRecord> recorded_hand_digest(const SqliteStore& store,
                                                            std::string_view name) {
  const std::optional<std::int64_t> id = store.hand_id(name);
  return id ? store.hand_digest(*id) : std::nullopt;
}

/// Throws `Error` naming the hand, both digests and what to do when `store` records for the
/// hand `name` another digest (or DOF count) than `now`'s; nothing when it records `now`'s
/// or none.
inline void check_hand_digest(const SqliteStore& store, std::string_view name,
                              const HandDigestRecord& now) {
  const std::optional<HandDigestRecord> recorded = recorded_hand_digest(store, name);
  if (!recorded || (recorded->digest == now.digest && recorded->dofs == now.dofs)) return;
  throw Error(store.path().string(), "hand '" + std::string(name) + "'",
              "its grasps were planned with hand digest " + recorded->digest + " (" +
                  std::to_string(recorded->dofs) + " DOFs), but the hand of that name is now " +
                  now.digest + " (" + std::to_string(now.dofs) +
                  " DOFs): the hand changed since; build into a new database, or build with the "
                  "hand as it was");
}

/// Records `now` as the digest of the hand `name` (inserting the hand row when missing) unless
/// one is recorded, and returns the hand's id. Call `check_hand_digest` first.
inline std::int64_t record_hand_digest(SqliteStore& store, const std::string& name,
                                       HandDigestRecord now) {
  now.hand_id = store.ensure_hand(name);
  if (!store.hand_digest(now.hand_id)) store.insert_hand_digest(now);
  return now.hand_id;
}

}  // namespace graspdb
