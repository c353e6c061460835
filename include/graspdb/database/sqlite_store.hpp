#pragma once
/// \file
/// `SqliteStore`: the grasp database in one SQLite 3 file, with the CGDB's tables and column
/// names (those GraspIt!'s `src/DBase/DBPlanner/sql_database_manager.cpp` queries), so that
/// SQL written for the CGDB carries over, plus graspdb's own columns (prefixed the same way),
/// its `build_job` table and a key/value `graspdb_meta` table.
///
/// Units: the store keeps SI, metres and radians, in every column (the CGDB itself stores
/// millimetres; the CGDB text format, `database/cgdb_text.hpp`, converts). Arrays are TEXT in
/// the CGDB's brace encodings: positions `{0,tx,ty,tz,qw,qx,qy,qz}` (0 = SPACE_COMPLETE),
/// joints `{5,q0,q1,...}` (5 = POSE_DOF, DOF values), contacts `{x1,y1,z1,x2,...}`; doubles
/// are written in their shortest round-trip form, so every value reads back bit-exactly. A
/// quaternion does not round-trip a rotation matrix exactly, so graspdb also keeps each pose
/// as its 3 x 4 matrix `{r00,r01,r02,tx,r10,...,tz}` (`grasp_pregrasp_transform`,
/// `grasp_grasp_transform`, `alignment`), which is what the store reads back.
///
/// Files: `open` refuses, with an `Error` naming the file and the reason and without
/// modifying it, a missing file (unless `OpenMode::create`), a file that is not SQLite, a
/// truncated or corrupt SQLite file, an SQLite database that is not a graspdb store (another
/// `application_id` or foreign tables), and a graspdb store of another schema version
/// (`PRAGMA user_version`, also in `graspdb_meta`) or without its tables or triggers. Only
/// the header and the schema are read on opening: `damage()` asks SQLite to read the rest,
/// and `graspdb check` (`database/store_check.hpp`) checks every invariant and job digest.
///
/// Versions: schema version 2 keeps a content digest per done job (`build_job_digest`,
/// `database/job_digest.hpp`) and holds the job rules in triggers (see `store_triggers`: a
/// pending job has no grasps; a job is marked done before its grasps, in one transaction, and
/// holds at most the grasps it counts), so no writer stores a job's grasps twice. Version 3
/// records the digest of each hand its builds used (`hand_digest`, `hand/hand_digest.hpp`).
/// An older store opens read-only as it is (no hand digests, and for version 1 no job
/// digests); opened for writing it is migrated in place, in one transaction (the digests of a
/// version-1 store's done jobs computed from its grasps as they are then).
///
/// Journal: a writable store runs in WAL mode with `synchronous = NORMAL`: a committed
/// transaction survives the process being killed at any moment (SIGKILL), though not
/// necessarily a power cut; a busy database is retried for 5 s, so a reader next to a running
/// build works. Closing the last connection of a writable store switches the file back to
/// the rollback journal (no `-wal` or `-shm` file remains), and a read-only open writes
/// nothing beside the file (`mode=ro`), so a finished store reads from read-only media; a
/// store still in WAL mode (killed writer, older graspdb) reads there too unless its log
/// holds commits not yet in the file. Foreign keys are enforced.
///
/// Thread safety: one connection per store object; a store is used from one thread at a
/// time (const queries too: they use the cached prepared statements). Open one store per
/// thread, or give one thread the writing (the builder does).

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/detail/sqlite.hpp"
#include "graspdb/database/detail/sqlite_schema.hpp"
#include "graspdb/database/job_digest.hpp"
#include "graspdb/database/records.hpp"

namespace graspdb {

/// How `SqliteStore::open` treats the file.
enum class OpenMode {
  /// An existing store, queries only.
  read_only,
  /// An existing store, queries and writes.
  read_write,
  /// Like read_write, creating a new empty store when the file is missing (or empty).
  create
};

/// The grasp database in an SQLite file (see the file comment for schema, units, errors and
/// thread safety). Move-only; closing happens in the destructor and never throws.
class SqliteStore {
 public:
  /// An explicit transaction (`BEGIN IMMEDIATE`): the writes made while it is open commit
  /// together on `commit()`, and are rolled back if it is destroyed without one. The store's
  /// own multi-row writes (`complete_job`, `replace_neighbours`) nest inside it.
  class Transaction {
   public:
    Transaction(Transaction&& other) noexcept
        : connection_(std::exchange(other.connection_, nullptr)) {}
    Transaction& operator=(Transaction&&) = delete;
    Transaction(const Transaction&) = delete;
    ~Transaction() {
      if (connection_) connection_->execute_noexcept("ROLLBACK");
    }
    /// Commits; throws `Error` when SQLite refuses (the transaction is then rolled back).
    void commit() {
      if (!connection_) throw Error("transaction", "", "already committed");
      detail::SqliteConnection* c = std::exchange(connection_, nullptr);
      try {
        c->execute("COMMIT");
      } catch (...) {
        c->execute_noexcept("ROLLBACK");
        throw;
      }
    }

   private:
    friend class SqliteStore;
    explicit Transaction(detail::SqliteConnection& c) : connection_(&c) {
      if (sqlite3_get_autocommit(c.db()) == 0) {
        throw Error(c.path().string(), "transaction", "a transaction is already open");
      }
      c.execute("BEGIN IMMEDIATE");
    }
    detail::SqliteConnection* connection_;
  };

  /// Figures for `graspdb stats` (the paper's Table I).
  struct Counts {
    std::int64_t original_models = 0;
    std::int64_t scaled_models = 0;
    std::int64_t hands = 0;
    std::int64_t grasps = 0;
    std::int64_t jobs_done = 0;
    std::int64_t jobs_pending = 0;
    /// Sum of the done jobs' seconds.
    double job_seconds = 0.0;
    /// Every hand by name (ascending) with its number of grasps (0 included).
    std::vector<std::pair<std::string, std::int64_t>> grasps_per_hand;
  };

  /// The schema version this graspdb writes (`PRAGMA user_version`).
  static constexpr int schema_version = detail::store_schema_version;
  /// The oldest schema version it opens (read-only as it is, migrated when opened for writing).
  static constexpr int oldest_schema_version = detail::oldest_store_schema_version;

  /// Opens (or with `OpenMode::create` creates) the store in `file`. Throws `Error` naming
  /// the file and the reason for a missing, foreign, truncated, corrupt or other-version file.
  static SqliteStore open(const std::filesystem::path& file, OpenMode mode) {
    return SqliteStore(detail::open_store_connection(file, mode == OpenMode::read_only,
                                                     mode == OpenMode::create));
  }

  SqliteStore(SqliteStore&&) noexcept = default;
  SqliteStore& operator=(SqliteStore&&) noexcept = default;

  /// The file this store was opened from.
  const std::filesystem::path& path() const noexcept { return c_->path(); }

  /// Starts an explicit transaction (`BEGIN IMMEDIATE`). Throws when one is already open.
  Transaction transaction() { return Transaction(*c_); }

  // ---- inserts (id 0: a new id; a positive id: that id) -----------------------------------

  /// Inserts an original model (and its label into the tag index). Throws on a duplicate name
  /// or id, or a tag that is empty or holds `,{}` or whitespace.
  std::int64_t insert_original_model(const OriginalModelRecord& r) {
    check_name("original model name", r.name);
    for (const std::string& tag : r.label) check_tag(tag);
    detail::SqliteAtomic atomic(*c_);
    detail::SqliteQuery q(*c_, detail::sql::insert_original_model);
    bind_id(q, r.id).bind(r.name).bind(r.geometry_path).bind(detail::tags_text(r.label));
    q.bind(r.rescale).bind(r.approximate_radius);
    q.bind(detail::brace(std::span<const double>(r.center_of_mass.data(), 3)));
    q.bind(detail::brace(detail::matrix_rows(r.principal_axes)));
    q.bind(detail::brace(r.descriptor));
    q.run();
    const std::int64_t id = sqlite3_last_insert_rowid(c_->db());
    for (std::size_t i = 0; i < r.label.size(); ++i) {
      detail::SqliteQuery t(*c_, detail::sql::insert_tag);
      t.bind(id).bind(static_cast<std::int64_t>(i)).bind(r.label[i]).run();
    }
    atomic.commit();
    return id;
  }

  /// Inserts a scaled model of an existing original model; unique by name and by (model,
  /// scale).
  std::int64_t insert_scaled_model(const ScaledModelRecord& r) {
    check_name("scaled model name", r.name);
    detail::SqliteQuery q(*c_, detail::sql::insert_scaled_model);
    bind_id(q, r.id).bind(r.name).bind(r.scale).bind(r.original_model_id);
    q.bind(r.approximate_radius).run();
    return sqlite3_last_insert_rowid(c_->db());
  }

  /// Inserts a hand row (name unique).
  std::int64_t insert_hand(const HandRecord& r) {
    check_name("hand name", r.name);
    detail::SqliteQuery q(*c_, detail::sql::insert_hand);
    bind_id(q, r.id).bind(r.name).run();
    return sqlite3_last_insert_rowid(c_->db());
  }

  /// The id of the hand `name`, inserting it when missing.
  std::int64_t ensure_hand(const std::string& name) {
    if (const auto id = hand_id(name)) return *id;
    return insert_hand({0, name});
  }

  /// The id of the hand `name`, if stored.
  std::optional<std::int64_t> hand_id(std::string_view name) const {
    return find_id(detail::sql::hand_id_by_name, name);
  }

  /// Records the digest of hand `r.hand_id` (an existing hand without one); throws when the
  /// hand has a digest already, the digest is not 16 lowercase hex digits or the DOF count is
  /// not positive.
  void insert_hand_digest(const HandDigestRecord& r) {
    const std::string what = "hand digest of hand " + std::to_string(r.hand_id);
    if (r.digest.size() != 16 ||
        r.digest.find_first_not_of("0123456789abcdef") != std::string::npos) {
      throw Error(path().string(), what, "'" + r.digest + "' is not 16 lowercase hex digits");
    }
    if (r.dofs < 1) throw Error(path().string(), what, "the DOF count must be positive");
    detail::SqliteQuery q(*c_, detail::sql::insert_hand_digest);
    q.bind(r.hand_id).bind(r.digest).bind(static_cast<std::int64_t>(r.dofs)).run();
  }

  /// Inserts a grasp source row (name unique).
  std::int64_t insert_grasp_source(const GraspSourceRecord& r) {
    check_name("grasp source name", r.name);
    detail::SqliteQuery q(*c_, detail::sql::insert_grasp_source);
    bind_id(q, r.id).bind(r.name).bind(r.description).run();
    return sqlite3_last_insert_rowid(c_->db());
  }

  /// The id of the grasp source `name`, inserting it (with `description`) when missing.
  std::int64_t ensure_grasp_source(const std::string& name, const std::string& description) {
    if (const auto id = find_id(detail::sql::grasp_source_id_by_name, name)) return *id;
    return insert_grasp_source({0, name, description});
  }

  /// Inserts a grasp. Its scaled model, hand and source must exist; `grasp.hand` must be
  /// empty or the hand's name. A grasp of a build job is refused unless the job is done and
  /// holds fewer grasps than it counts (the schema's rule); the grasp that completes a done job
  /// without a digest (an importer's or a merge's, which write the job first) stores it.
  std::int64_t insert_grasp(const GraspRecord& r) {
    detail::SqliteAtomic atomic(*c_);
    const std::int64_t id = insert_grasp_row(r);
    digest_if_complete(r.scaled_model_id, r.hand_id);
    atomic.commit();
    return id;
  }

 private:
  std::int64_t insert_grasp_row(const GraspRecord& r) {
    const std::optional<std::string> hand = hand_name(r.hand_id);
    if (hand && !r.grasp.hand.empty() && r.grasp.hand != *hand) {
      throw Error(path().string(), "grasp of hand " + std::to_string(r.hand_id),
                  "the grasp names hand '" + r.grasp.hand + "' but hand_id " +
                      std::to_string(r.hand_id) + " is '" + *hand + "'");
    }
    detail::SqliteQuery q(*c_, detail::sql::insert_grasp);
    bind_id(q, r.id).bind(r.scaled_model_id).bind(r.hand_id).bind(r.grasp_source_id);
    detail::bind_grasp_columns(q, r.grasp);
    q.run();
    return sqlite3_last_insert_rowid(c_->db());
  }

  /// Stores the digest of the done job of (scaled model, hand) when it has none and holds
  /// every grasp it counts.
  void digest_if_complete(std::int64_t scaled_model_id, std::int64_t hand_id) {
    const std::optional<BuildJobRecord> j = job(scaled_model_id, hand_id);
    if (!j || j->status != JobStatus::done || stored_job_digest(j->id)) return;
    {
      detail::SqliteQuery n(*c_, detail::sql::count_grasps_of);
      n.bind(scaled_model_id).bind(hand_id);
      if (!n.step() || n.integer(0) != j->grasps) return;
    }
    detail::SqliteQuery q(*c_, detail::sql::set_job_digest);
    q.bind(detail::stored_rows_digest(*c_, j->id)).bind(j->id).run();
  }

 public:

  /// Inserts a distance function row (name unique).
  std::int64_t insert_distance_function(const DistanceFunctionRecord& r) {
    check_name("distance function name", r.name);
    detail::SqliteQuery q(*c_, detail::sql::insert_distance_function);
    bind_id(q, r.id).bind(r.name).bind(r.description).run();
    return sqlite3_last_insert_rowid(c_->db());
  }

  /// The id of the distance function `name`, inserting it when missing.
  std::int64_t ensure_distance_function(const std::string& name, const std::string& description) {
    if (const auto id = find_id(detail::sql::distance_function_id_by_name, name)) return *id;
    return insert_distance_function({0, name, description});
  }

  /// Inserts one neighbour row.
  std::int64_t insert_neighbour(const NeighbourRecord& r) {
    detail::SqliteQuery q(*c_, detail::sql::insert_neighbour);
    bind_id(q, r.id).bind(r.original_model_id).bind(r.neighbour_original_model_id);
    q.bind(r.distance_function_id).bind(r.distance).run();
    return sqlite3_last_insert_rowid(c_->db());
  }

  /// Replaces the neighbours of one model under one distance function, atomically. Each
  /// record's model and function ids must be 0 (filled in) or equal the arguments.
  void replace_neighbours(std::int64_t original_model_id, std::int64_t distance_function_id,
                          std::span<const NeighbourRecord> neighbours) {
    detail::SqliteAtomic atomic(*c_);
    {
      detail::SqliteQuery d(*c_, detail::sql::delete_neighbours);
      d.bind(original_model_id).bind(distance_function_id).run();
    }
    for (NeighbourRecord n : neighbours) {
      if ((n.original_model_id != 0 && n.original_model_id != original_model_id) ||
          (n.distance_function_id != 0 && n.distance_function_id != distance_function_id)) {
        throw Error(path().string(), "neighbours of model " + std::to_string(original_model_id),
                    "a record belongs to another model or distance function");
      }
      n.original_model_id = original_model_id;
      n.distance_function_id = distance_function_id;
      insert_neighbour(n);
    }
    atomic.commit();
  }

  /// Inserts an alignment method row (name unique).
  std::int64_t insert_alignment_method(const AlignmentMethodRecord& r) {
    check_name("alignment method name", r.name);
    detail::SqliteQuery q(*c_, detail::sql::insert_alignment_method);
    bind_id(q, r.id).bind(r.name).run();
    return sqlite3_last_insert_rowid(c_->db());
  }

  /// The id of the alignment method `name`, inserting it when missing.
  std::int64_t ensure_alignment_method(const std::string& name) {
    if (const auto id = find_id(detail::sql::alignment_method_id_by_name, name)) return *id;
    return insert_alignment_method({0, name});
  }

  /// Inserts an alignment row.
  std::int64_t insert_alignment(const AlignmentRecord& r) {
    detail::SqliteQuery q(*c_, detail::sql::insert_alignment);
    bind_id(q, r.id).bind(r.original_model_id).bind(r.alignment_original_model_id);
    q.bind(r.alignment_method_id).bind(detail::brace(detail::pose_rows(r.alignment))).run();
    return sqlite3_last_insert_rowid(c_->db());
  }

  /// Inserts a build job (usually pending); unique per (scaled model, hand). The schema
  /// refuses a pending job whose scaled model and hand have grasps, and a done one counting
  /// fewer than they have; a done job whose grasps are all there gets its digest at once, else
  /// when its last grasp is inserted (`insert_grasp`).
  std::int64_t insert_job(const BuildJobRecord& r) {
    detail::SqliteAtomic atomic(*c_);
    detail::SqliteQuery q(*c_, detail::sql::insert_job);
    bind_id(q, r.id).bind(r.scaled_model_id).bind(r.hand_id).bind(detail::status_text(r.status));
    q.bind(static_cast<std::int64_t>(r.seed)).bind(r.seconds).bind(r.grasps).bind(r.evaluations);
    q.run();
    const std::int64_t id = sqlite3_last_insert_rowid(c_->db());
    digest_if_complete(r.scaled_model_id, r.hand_id);
    atomic.commit();
    return id;
  }

  /// Stores a finished job's grasps and marks it done, in one transaction: either all of it
  /// is committed or nothing (a failing grasp leaves the job pending with no grasps). The done
  /// mark, with the grasps' count and digest (`job_digest`), comes first and the grasps after
  /// it, as the schema demands. Each grasp's scaled model and hand ids must be 0 (filled in
  /// from the job) or the job's. Throws when the job does not exist or is already done.
  void complete_job(std::int64_t job_id, double seconds, std::int64_t evaluations,
                    std::span<const GraspRecord> grasps) {
    detail::SqliteAtomic atomic(*c_);
    std::int64_t scaled_model_id = 0;
    std::int64_t hand = 0;
    {
      detail::SqliteQuery q(*c_, detail::sql::job_by_id);
      q.bind(job_id);
      if (!q.step()) {
        throw Error(path().string(), "build job " + std::to_string(job_id), "no such job");
      }
      if (q.text(3) != "pending") {
        throw Error(path().string(), "build job " + std::to_string(job_id), "already done");
      }
      scaled_model_id = q.integer(1);
      hand = q.integer(2);
    }
    JobDigest digest;
    for (const GraspRecord& g : grasps) {
      if ((g.scaled_model_id != 0 && g.scaled_model_id != scaled_model_id) ||
          (g.hand_id != 0 && g.hand_id != hand)) {
        throw Error(path().string(), "build job " + std::to_string(job_id),
                    "a grasp belongs to another scaled model or hand than the job");
      }
      digest.add_grasp(g.grasp);
    }
    {
      detail::SqliteQuery q(*c_, detail::sql::complete_job);
      q.bind(seconds).bind(static_cast<std::int64_t>(grasps.size())).bind(evaluations);
      q.bind(digest.text()).bind(job_id).run();
    }
    for (GraspRecord g : grasps) {
      g.scaled_model_id = scaled_model_id;
      g.hand_id = hand;
      insert_grasp_row(g);
    }
    atomic.commit();
  }

  // ---- queries ----------------------------------------------------------------------------

  /// Every original model, by id.
  std::vector<OriginalModelRecord> original_models() const {
    std::vector<OriginalModelRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::original_models);
    while (q.step()) out.push_back(read_original_model(q));
    return out;
  }

  /// The original model called `name`, if stored.
  std::optional<OriginalModelRecord> original_model(std::string_view name) const {
    detail::SqliteQuery q(*c_, detail::sql::original_model_by_name);
    q.bind(name);
    if (!q.step()) return std::nullopt;
    return read_original_model(q);
  }

  /// The original model with id `id`, if stored.
  std::optional<OriginalModelRecord> original_model(std::int64_t id) const {
    detail::SqliteQuery q(*c_, detail::sql::original_model_by_id);
    q.bind(id);
    if (!q.step()) return std::nullopt;
    return read_original_model(q);
  }

  /// The ids of the original models tagged `tag` (at any level of their class path), by id.
  std::vector<std::int64_t> original_models_tagged(std::string_view tag) const {
    std::vector<std::int64_t> out;
    detail::SqliteQuery q(*c_, detail::sql::models_by_tag);
    q.bind(tag);
    while (q.step()) out.push_back(q.integer(0));
    return out;
  }

  /// Every scaled model, by id.
  std::vector<ScaledModelRecord> scaled_models() const {
    std::vector<ScaledModelRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::scaled_models);
    while (q.step()) out.push_back(read_scaled_model(q));
    return out;
  }

  /// The scaled versions of one original model, by increasing approximate radius.
  std::vector<ScaledModelRecord> scaled_models_of(std::int64_t original_model_id) const {
    std::vector<ScaledModelRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::scaled_models_of);
    q.bind(original_model_id);
    while (q.step()) out.push_back(read_scaled_model(q));
    return out;
  }

  /// The scaled model with id `id`, if stored.
  std::optional<ScaledModelRecord> scaled_model(std::int64_t id) const {
    detail::SqliteQuery q(*c_, detail::sql::scaled_model_by_id);
    q.bind(id);
    if (!q.step()) return std::nullopt;
    return read_scaled_model(q);
  }

  /// Every hand, by id.
  std::vector<HandRecord> hands() const {
    std::vector<HandRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::hands);
    while (q.step()) out.push_back({q.integer(0), q.text(1)});
    return out;
  }

  /// The name of hand `id`, if stored.
  std::optional<std::string> hand_name(std::int64_t id) const {
    detail::SqliteQuery q(*c_, detail::sql::hand_name_by_id);
    q.bind(id);
    if (!q.step()) return std::nullopt;
    return q.text(0);
  }

  /// Every recorded hand digest, by hand id (none in a store older than version 3).
  std::vector<HandDigestRecord> hand_digests() const {
    std::vector<HandDigestRecord> out;
    if (file_schema_version() < 3) return out;
    detail::SqliteQuery q(*c_, detail::sql::hand_digests);
    while (q.step()) out.push_back(read_hand_digest(q));
    return out;
  }

  /// The digest recorded for hand `hand_id`, if any.
  std::optional<HandDigestRecord> hand_digest(std::int64_t hand_id) const {
    if (file_schema_version() < 3) return std::nullopt;
    detail::SqliteQuery q(*c_, detail::sql::hand_digest_of);
    q.bind(hand_id);
    if (!q.step()) return std::nullopt;
    return read_hand_digest(q);
  }

  /// Every grasp source, by id.
  std::vector<GraspSourceRecord> grasp_sources() const {
    std::vector<GraspSourceRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::grasp_sources);
    while (q.step()) out.push_back({q.integer(0), q.text(1), q.text(2)});
    return out;
  }

  /// The grasps of one hand on one scaled model, by grasp id.
  std::vector<GraspRecord> grasps(std::int64_t scaled_model_id, std::int64_t hand_id) const {
    std::vector<GraspRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::grasps_of);
    q.bind(scaled_model_id).bind(hand_id);
    while (q.step()) out.push_back(read_grasp(q));
    return out;
  }

  /// Every grasp, by grasp id.
  std::vector<GraspRecord> all_grasps() const {
    std::vector<GraspRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::all_grasps);
    while (q.step()) out.push_back(read_grasp(q));
    return out;
  }

  /// Every distance function, by id.
  std::vector<DistanceFunctionRecord> distance_functions() const {
    std::vector<DistanceFunctionRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::distance_functions);
    while (q.step()) out.push_back({q.integer(0), q.text(1), q.text(2)});
    return out;
  }

  /// The id of the distance function `name`, if stored.
  std::optional<std::int64_t> distance_function_id(std::string_view name) const {
    return find_id(detail::sql::distance_function_id_by_name, name);
  }

  /// The `limit` nearest stored neighbours of one model under one distance function, by
  /// increasing distance (ties by id).
  std::vector<NeighbourRecord> neighbours(std::int64_t original_model_id,
                                          std::int64_t distance_function_id,
                                          int limit = 25) const {
    std::vector<NeighbourRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::neighbours_of);
    q.bind(original_model_id).bind(distance_function_id).bind(static_cast<std::int64_t>(limit));
    while (q.step()) out.push_back(read_neighbour(q));
    return out;
  }

  /// Every neighbour row, by id.
  std::vector<NeighbourRecord> all_neighbours() const {
    std::vector<NeighbourRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::all_neighbours);
    while (q.step()) out.push_back(read_neighbour(q));
    return out;
  }

  /// Every alignment method, by id.
  std::vector<AlignmentMethodRecord> alignment_methods() const {
    std::vector<AlignmentMethodRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::alignment_methods);
    while (q.step()) out.push_back({q.integer(0), q.text(1)});
    return out;
  }

  /// Every alignment, by id.
  std::vector<AlignmentRecord> alignments() const {
    std::vector<AlignmentRecord> out;
    detail::SqliteQuery q(*c_, detail::sql::alignments);
    while (q.step()) {
      AlignmentRecord a;
      a.id = q.integer(0);
      a.original_model_id = q.integer(1);
      a.alignment_original_model_id = q.integer(2);
      a.alignment_method_id = q.integer(3);
      a.alignment = detail::pose_from_rows(doubles(q, 4, "alignment", a.id, 12));
      out.push_back(a);
    }
    return out;
  }

  /// Every build job, by id.
  std::vector<BuildJobRecord> jobs() const { return read_jobs(detail::sql::jobs); }

  /// The pending build jobs, by id.
  std::vector<BuildJobRecord> pending_jobs() const { return read_jobs(detail::sql::pending_jobs); }

  /// The job of one scaled model and hand, if stored.
  std::optional<BuildJobRecord> job(std::int64_t scaled_model_id, std::int64_t hand_id) const {
    detail::SqliteQuery q(*c_, detail::sql::job_of);
    q.bind(scaled_model_id).bind(hand_id);
    if (!q.step()) return std::nullopt;
    return read_job(q);
  }

  /// The digest stored with done job `job_id` when its grasps were stored; nullopt for a
  /// pending job, one stored without (a version-1 store) or a missing job.
  std::optional<std::string> stored_job_digest(std::int64_t job_id) const {
    if (file_schema_version() < 2) return std::nullopt;
    detail::SqliteQuery q(*c_, detail::sql::job_digest_of);
    q.bind(job_id);
    if (!q.step() || q.type(0) == SQLITE_NULL) return std::nullopt;
    return q.text(0);
  }

  /// The digest of job `job_id`'s grasps as the store holds them now (`database/
  /// job_digest.hpp`); it equals `stored_job_digest` unless a grasp changed since.
  std::string computed_job_digest(std::int64_t job_id) const {
    return detail::stored_rows_digest(*c_, job_id);
  }

  /// The pending jobs that have grasps stored (none in a version-2 store: the schema refuses
  /// that state), with their number of grasps, by job id.
  std::vector<std::pair<std::int64_t, std::int64_t>> pending_jobs_with_grasps() const {
    std::vector<std::pair<std::int64_t, std::int64_t>> out;
    detail::SqliteQuery q(*c_, detail::sql::pending_jobs_with_grasps);
    while (q.step()) out.emplace_back(q.integer(0), q.integer(1));
    return out;
  }

  /// The file's schema version (`PRAGMA user_version`): `schema_version`, or 1 for a
  /// version-1 store opened read-only.
  int file_schema_version() const {
    return static_cast<int>(detail::query_integer(*c_, "PRAGMA user_version"));
  }

  /// SQLite's own findings on the file's pages and indexes, at most `limit` lines: `PRAGMA
  /// quick_check` (every page read, O(file size)), or with `thorough` `PRAGMA
  /// integrity_check` (index contents too). Empty when SQLite finds the file sound.
  std::vector<std::string> damage(bool thorough = false, int limit = 100) const {
    std::vector<std::string> out;
    const std::string sql = std::string(thorough ? "PRAGMA integrity_check(" : "PRAGMA quick_check(") +
                            std::to_string(limit) + ")";
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(c_->db(), sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      out.push_back(c_->reason());
      return out;
    }
    int rc = 0;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
      const auto* text = sqlite3_column_text(stmt, 0);
      const std::string line = text ? reinterpret_cast<const char*>(text) : "";
      if (line != "ok") out.push_back(line);
    }
    if (rc != SQLITE_DONE) out.push_back(sqlite3_errmsg(c_->db()));
    sqlite3_finalize(stmt);
    return out;
  }

  /// The meta value of `key`, if set.
  std::optional<std::string> meta(std::string_view key) const {
    detail::SqliteQuery q(*c_, detail::sql::meta_value);
    q.bind(key);
    if (!q.step()) return std::nullopt;
    return q.text(0);
  }

  /// Sets (inserts or replaces) the meta value of `key`.
  void set_meta(std::string_view key, std::string_view value) {
    detail::SqliteQuery q(*c_, detail::sql::set_meta);
    q.bind(key).bind(value).run();
  }

  /// Every meta key and value, by key.
  std::vector<std::pair<std::string, std::string>> meta_entries() const {
    std::vector<std::pair<std::string, std::string>> out;
    detail::SqliteQuery q(*c_, detail::sql::meta_entries);
    while (q.step()) out.emplace_back(q.text(0), q.text(1));
    return out;
  }

  /// The figures of the paper's Table I, and the build's progress.
  Counts counts() const {
    Counts c;
    c.original_models = count(detail::sql::count_original_models);
    c.scaled_models = count(detail::sql::count_scaled_models);
    c.hands = count(detail::sql::count_hands);
    c.grasps = count(detail::sql::count_grasps);
    c.jobs_done = count(detail::sql::count_jobs_done);
    c.jobs_pending = count(detail::sql::count_jobs_pending);
    {
      detail::SqliteQuery q(*c_, detail::sql::sum_job_seconds);
      if (q.step()) c.job_seconds = q.real(0);
    }
    detail::SqliteQuery q(*c_, detail::sql::grasps_per_hand);
    while (q.step()) c.grasps_per_hand.emplace_back(q.text(0), q.integer(1));
    return c;
  }

  /// The underlying connection (for the library's own multi-table operations).
  detail::SqliteConnection& connection() const noexcept { return *c_; }

 private:
  explicit SqliteStore(std::unique_ptr<detail::SqliteConnection> c) : c_(std::move(c)) {}

  static detail::SqliteQuery& bind_id(detail::SqliteQuery& q, std::int64_t id) {
    return id == 0 ? q.bind_null() : q.bind(id);
  }

  void check_name(std::string_view what, std::string_view name) const {
    if (name.empty()) throw Error(path().string(), std::string(what), "is empty");
    if (name.find_first_of("\t\n\r") != std::string_view::npos) {
      throw Error(path().string(), std::string(what) + " '" + std::string(name) + "'",
                  "holds a tab or line break");
    }
  }

  void check_tag(std::string_view tag) const {
    if (tag.empty() || tag.find_first_of(",{}\" \t\n\r") != std::string_view::npos) {
      throw Error(path().string(), "tag '" + std::string(tag) + "'",
                  "must be non-empty without commas, braces, quotes or whitespace");
    }
  }

  std::optional<std::int64_t> find_id(const char* sql, std::string_view name) const {
    detail::SqliteQuery q(*c_, sql);
    q.bind(name);
    if (!q.step()) return std::nullopt;
    return q.integer(0);
  }

  std::int64_t count(const char* sql) const {
    detail::SqliteQuery q(*c_, sql);
    return q.step() ? q.integer(0) : 0;
  }

  /// The doubles of a brace column; `expected` > 0 demands that many. Throws naming the row.
  std::vector<double> doubles(const detail::SqliteQuery& q, int column, const char* what,
                              std::int64_t row, std::size_t expected = 0,
                              std::optional<int> code = std::nullopt) const {
    auto values = detail::parse_brace(q.text(column), code);
    if (!values || (expected != 0 && values->size() != expected)) {
      throw Error(path().string(), std::string(what) + " of row " + std::to_string(row),
                  "malformed array '" + q.text(column) + "'");
    }
    return std::move(*values);
  }

  OriginalModelRecord read_original_model(const detail::SqliteQuery& q) const {
    OriginalModelRecord r;
    r.id = q.integer(0);
    r.name = q.text(1);
    r.geometry_path = q.text(2);
    const auto tags = detail::parse_tags(q.text(3));
    if (!tags) {
      throw Error(path().string(), "original_model_tags of row " + std::to_string(r.id),
                  "malformed array '" + q.text(3) + "'");
    }
    r.label = *tags;
    r.rescale = q.real(4);
    r.approximate_radius = q.real(5);
    const auto com = doubles(q, 6, "original_model_center_of_mass", r.id, 3);
    r.center_of_mass = Vec3(com[0], com[1], com[2]);
    r.principal_axes =
        detail::matrix_from_rows(doubles(q, 7, "original_model_principal_axes", r.id, 9));
    r.descriptor = doubles(q, 8, "original_model_descriptor", r.id);
    return r;
  }

  static ScaledModelRecord read_scaled_model(const detail::SqliteQuery& q) {
    ScaledModelRecord r;
    r.id = q.integer(0);
    r.name = q.text(1);
    r.scale = q.real(2);
    r.original_model_id = q.integer(3);
    r.approximate_radius = q.real(4);
    return r;
  }

  static HandDigestRecord read_hand_digest(const detail::SqliteQuery& q) {
    return {q.integer(0), q.text(1), static_cast<int>(q.integer(2))};
  }

  static NeighbourRecord read_neighbour(const detail::SqliteQuery& q) {
    return {q.integer(0), q.integer(1), q.integer(2), q.integer(3), q.real(4)};
  }

  GraspRecord read_grasp(const detail::SqliteQuery& q) const {
    GraspRecord r;
    r.id = q.integer(0);
    r.scaled_model_id = q.integer(1);
    r.hand_id = q.integer(2);
    r.grasp_source_id = q.integer(3);
    Grasp& g = r.grasp;
    g.hand = q.text(4);
    g.pregrasp_dofs = doubles(q, 5, "grasp_pregrasp_joints", r.id, 0, detail::pose_dof_code);
    g.grasp_dofs = doubles(q, 6, "grasp_grasp_joints", r.id, 0, detail::pose_dof_code);
    g.epsilon = q.real(7);
    g.volume = q.real(8);
    g.energy = q.real(9);
    g.pregrasp_eigen = doubles(q, 10, "grasp_pregrasp_eigen", r.id);
    g.pregrasp_pose = detail::pose_from_rows(doubles(q, 11, "grasp_pregrasp_transform", r.id, 12));
    g.grasp_pose = detail::pose_from_rows(doubles(q, 12, "grasp_grasp_transform", r.id, 12));
    g.grasp_joints = doubles(q, 13, "grasp_grasp_joint_angles", r.id);
    const auto points = doubles(q, 14, "grasp_contacts", r.id);
    const auto normals = doubles(q, 15, "grasp_contact_normals", r.id);
    const auto mus = doubles(q, 16, "grasp_contact_mu", r.id);
    const auto links = doubles(q, 17, "grasp_contact_links", r.id);
    const auto frames = doubles(q, 18, "grasp_contact_frames", r.id);
    const std::size_t n = mus.size();
    if (points.size() != 3 * n || normals.size() != 3 * n || links.size() != n ||
        frames.size() != 9 * n) {
      throw Error(path().string(), "grasp_contacts of row " + std::to_string(r.id),
                  "the contact columns disagree on the number of contacts");
    }
    g.contacts.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      Contact& c = g.contacts[i];
      c.point = Vec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
      c.normal = Vec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
      c.mu = mus[i];
      c.link = static_cast<int>(links[i]);
      c.frame = detail::matrix_from_rows(std::span<const double>(frames).subspan(9 * i, 9));
    }
    return r;
  }

  static BuildJobRecord read_job(const detail::SqliteQuery& q) {
    BuildJobRecord r;
    r.id = q.integer(0);
    r.scaled_model_id = q.integer(1);
    r.hand_id = q.integer(2);
    r.status = q.text(3) == "done" ? JobStatus::done : JobStatus::pending;
    r.seed = static_cast<std::uint64_t>(q.integer(4));
    r.seconds = q.real(5);
    r.grasps = q.integer(6);
    r.evaluations = q.integer(7);
    return r;
  }

  std::vector<BuildJobRecord> read_jobs(const char* sql) const {
    std::vector<BuildJobRecord> out;
    detail::SqliteQuery q(*c_, sql);
    while (q.step()) out.push_back(read_job(q));
    return out;
  }

  std::unique_ptr<detail::SqliteConnection> c_;
};

}  // namespace graspdb
