#pragma once
/// \file
/// The SQLite store's schema (version 2; a version-1 store is migrated), its SQL statements,
/// the column encodings shared by reading and writing, and the checks that open a file as a
/// graspdb store or refuse it.

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/detail/sqlite.hpp"
#include "graspdb/database/job_digest.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb::detail {

/// The schema version (`PRAGMA user_version` and `graspdb_meta.schema_version`). Version 2
/// adds `build_job_digest` and the triggers that keep a job's grasps stored once
/// (`store_triggers`); version 3 the `hand_digest` table (`hand_digest_schema`). An older
/// store opens read-only as it is and is migrated in place when opened for writing.
inline constexpr int store_schema_version = 3;
/// The oldest schema version this graspdb opens.
inline constexpr int oldest_store_schema_version = 1;
/// `PRAGMA application_id` of a graspdb store: "GRDB".
inline constexpr std::int64_t store_application_id = 0x47524442;

/// The schema's tables and indexes. Column names follow the CGDB (every column prefixed with its
/// table's name; `neighbor` spelt as the CGDB spells it); graspdb's additions are marked.
inline constexpr const char* store_schema = R"sql(
CREATE TABLE graspdb_meta (
  graspdb_meta_key TEXT PRIMARY KEY,
  graspdb_meta_value TEXT NOT NULL);
CREATE TABLE original_model (
  original_model_id INTEGER PRIMARY KEY,
  original_model_name TEXT NOT NULL UNIQUE,
  original_model_geometry_path TEXT NOT NULL,
  original_model_tags TEXT NOT NULL,
  original_model_grasping_rescale REAL NOT NULL,
  original_model_approximate_radius REAL NOT NULL,
  original_model_center_of_mass TEXT NOT NULL,
  original_model_principal_axes TEXT NOT NULL,
  original_model_descriptor TEXT NOT NULL);
CREATE INDEX original_model_by_radius ON original_model(original_model_approximate_radius);
CREATE TABLE original_model_tag (
  original_model_id INTEGER NOT NULL REFERENCES original_model(original_model_id),
  original_model_tag_rank INTEGER NOT NULL,
  original_model_tag TEXT NOT NULL,
  PRIMARY KEY (original_model_id, original_model_tag_rank));
CREATE INDEX original_model_tag_by_tag ON original_model_tag(original_model_tag, original_model_id);
CREATE TABLE scaled_model (
  scaled_model_id INTEGER PRIMARY KEY,
  scaled_model_name TEXT NOT NULL UNIQUE,
  scaled_model_scale REAL NOT NULL,
  original_model_id INTEGER NOT NULL REFERENCES original_model(original_model_id),
  scaled_model_approximate_radius REAL NOT NULL,
  UNIQUE (original_model_id, scaled_model_scale));
CREATE INDEX scaled_model_by_radius ON scaled_model(scaled_model_approximate_radius);
CREATE TABLE hand (
  hand_id INTEGER PRIMARY KEY,
  hand_name TEXT NOT NULL UNIQUE);
CREATE TABLE grasp_source (
  grasp_source_id INTEGER PRIMARY KEY,
  grasp_source_name TEXT NOT NULL UNIQUE,
  grasp_source_description TEXT NOT NULL);
CREATE TABLE grasp (
  grasp_id INTEGER PRIMARY KEY,
  scaled_model_id INTEGER NOT NULL REFERENCES scaled_model(scaled_model_id),
  hand_id INTEGER NOT NULL REFERENCES hand(hand_id),
  grasp_source_id INTEGER NOT NULL REFERENCES grasp_source(grasp_source_id),
  grasp_pregrasp_joints TEXT NOT NULL,
  grasp_pregrasp_position TEXT NOT NULL,
  grasp_grasp_joints TEXT NOT NULL,
  grasp_grasp_position TEXT NOT NULL,
  grasp_contacts TEXT NOT NULL,
  grasp_epsilon_quality REAL NOT NULL,
  grasp_volume_quality REAL NOT NULL,
  grasp_energy REAL NOT NULL,
  grasp_pregrasp_eigen TEXT NOT NULL,
  grasp_pregrasp_transform TEXT NOT NULL,
  grasp_grasp_transform TEXT NOT NULL,
  grasp_grasp_joint_angles TEXT NOT NULL,
  grasp_contact_normals TEXT NOT NULL,
  grasp_contact_mu TEXT NOT NULL,
  grasp_contact_links TEXT NOT NULL,
  grasp_contact_frames TEXT NOT NULL);
CREATE INDEX grasp_by_model_and_hand ON grasp(scaled_model_id, hand_id, grasp_id);
CREATE TABLE distance_function (
  distance_function_id INTEGER PRIMARY KEY,
  distance_function_name TEXT NOT NULL UNIQUE,
  distance_function_description TEXT NOT NULL);
CREATE TABLE neighbor (
  neighbor_id INTEGER PRIMARY KEY,
  original_model_id INTEGER NOT NULL REFERENCES original_model(original_model_id),
  neighbor_original_model_id INTEGER NOT NULL REFERENCES original_model(original_model_id),
  distance_function_id INTEGER NOT NULL REFERENCES distance_function(distance_function_id),
  neighbor_distance REAL NOT NULL);
CREATE INDEX neighbor_by_model ON neighbor(original_model_id, distance_function_id, neighbor_distance);
CREATE TABLE alignment_method (
  alignment_method_id INTEGER PRIMARY KEY,
  alignment_method_name TEXT NOT NULL UNIQUE);
CREATE TABLE alignment (
  alignment_id INTEGER PRIMARY KEY,
  original_model_id INTEGER NOT NULL REFERENCES original_model(original_model_id),
  alignment_original_model_id INTEGER NOT NULL REFERENCES original_model(original_model_id),
  alignment_method_id INTEGER NOT NULL REFERENCES alignment_method(alignment_method_id),
  alignment TEXT NOT NULL);
CREATE TABLE build_job (
  build_job_id INTEGER PRIMARY KEY,
  scaled_model_id INTEGER NOT NULL REFERENCES scaled_model(scaled_model_id),
  hand_id INTEGER NOT NULL REFERENCES hand(hand_id),
  build_job_status TEXT NOT NULL CHECK (build_job_status IN ('pending', 'done')),
  build_job_seed INTEGER NOT NULL,
  build_job_seconds REAL NOT NULL,
  build_job_grasps INTEGER NOT NULL,
  build_job_evaluations INTEGER NOT NULL,
  build_job_digest TEXT,
  UNIQUE (scaled_model_id, hand_id));
CREATE INDEX build_job_by_status ON build_job(build_job_status, build_job_id);
)sql";

/// Version 3's table: per hand, the digest of the hand its grasps were planned with
/// (`hand/hand_digest.hpp`, 16 hex digits) and its number of DOFs, recorded when a build first
/// stores jobs for the hand, so that a build resumed with a changed hand of the same name is
/// refused (`database/hand_digests.hpp`). A hand without a row (a CGDB's, an import's) has
/// none recorded yet.
inline constexpr const char* hand_digest_schema = R"sql(
CREATE TABLE hand_digest (
  hand_id INTEGER PRIMARY KEY REFERENCES hand(hand_id),
  hand_digest TEXT NOT NULL,
  hand_digest_dofs INTEGER NOT NULL);
)sql";

/// The schema's guarantees on a job's grasps (the grasps of its scaled model and hand, any
/// source), held by SQLite whoever writes the file:
/// - a pending job has no grasps: a grasp is refused while its job is pending, a pending job
///   is refused while grasps of its key exist, and a done job goes back to pending only
///   without grasps;
/// - a job is marked done only while it has no grasps, and a done job holds at most the
///   grasps it counts (`build_job_grasps`): its grasps follow its done mark, in the same
///   transaction (`SqliteStore::complete_job`), and are never stored twice;
/// - a job and a grasp keep their scaled model and hand.
/// Grasps of a scaled model and hand without a job (a CGDB's own grasps) are free.
inline constexpr const char* store_triggers = R"sql(
CREATE TRIGGER grasp_of_a_pending_job BEFORE INSERT ON grasp
WHEN EXISTS (SELECT 1 FROM build_job j WHERE j.scaled_model_id = NEW.scaled_model_id
  AND j.hand_id = NEW.hand_id AND j.build_job_status = 'pending')
BEGIN SELECT RAISE(ABORT, 'grasp of a pending build job: a job''s grasps are stored after its done mark, in one transaction'); END;
CREATE TRIGGER grasp_beyond_its_job BEFORE INSERT ON grasp
WHEN EXISTS (SELECT 1 FROM build_job j WHERE j.scaled_model_id = NEW.scaled_model_id
  AND j.hand_id = NEW.hand_id AND j.build_job_status = 'done'
  AND j.build_job_grasps <= (SELECT count(*) FROM grasp g
    WHERE g.scaled_model_id = NEW.scaled_model_id AND g.hand_id = NEW.hand_id))
BEGIN SELECT RAISE(ABORT, 'grasp of a done build job that holds every grasp it counts: a job''s grasps are never stored twice'); END;
CREATE TRIGGER grasp_keeps_its_job BEFORE UPDATE OF scaled_model_id, hand_id ON grasp
WHEN NEW.scaled_model_id IS NOT OLD.scaled_model_id OR NEW.hand_id IS NOT OLD.hand_id
BEGIN SELECT RAISE(ABORT, 'a stored grasp keeps its scaled model and hand'); END;
CREATE TRIGGER build_job_pending_without_grasps BEFORE INSERT ON build_job
WHEN NEW.build_job_status = 'pending' AND EXISTS (SELECT 1 FROM grasp g
  WHERE g.scaled_model_id = NEW.scaled_model_id AND g.hand_id = NEW.hand_id)
BEGIN SELECT RAISE(ABORT, 'pending build job whose scaled model and hand have grasps stored'); END;
CREATE TRIGGER build_job_done_within_its_count BEFORE INSERT ON build_job
WHEN NEW.build_job_status = 'done' AND NEW.build_job_grasps < (SELECT count(*) FROM grasp g
  WHERE g.scaled_model_id = NEW.scaled_model_id AND g.hand_id = NEW.hand_id)
BEGIN SELECT RAISE(ABORT, 'done build job counting fewer grasps than its scaled model and hand have stored'); END;
CREATE TRIGGER build_job_keeps_its_key BEFORE UPDATE OF scaled_model_id, hand_id ON build_job
WHEN NEW.scaled_model_id IS NOT OLD.scaled_model_id OR NEW.hand_id IS NOT OLD.hand_id
BEGIN SELECT RAISE(ABORT, 'a build job keeps its scaled model and hand'); END;
CREATE TRIGGER build_job_done_mark BEFORE UPDATE OF build_job_status ON build_job
WHEN OLD.build_job_status = 'pending' AND NEW.build_job_status = 'done' AND EXISTS (SELECT 1
  FROM grasp g WHERE g.scaled_model_id = OLD.scaled_model_id AND g.hand_id = OLD.hand_id)
BEGIN SELECT RAISE(ABORT, 'build job marked done while grasps of its scaled model and hand are stored: its grasps follow its done mark, in one transaction'); END;
CREATE TRIGGER build_job_reopened BEFORE UPDATE OF build_job_status ON build_job
WHEN OLD.build_job_status = 'done' AND NEW.build_job_status = 'pending' AND EXISTS (SELECT 1
  FROM grasp g WHERE g.scaled_model_id = OLD.scaled_model_id AND g.hand_id = OLD.hand_id)
BEGIN SELECT RAISE(ABORT, 'build job set back to pending while its grasps are stored'); END;
CREATE TRIGGER build_job_count_kept BEFORE UPDATE OF build_job_grasps, build_job_status ON build_job
WHEN NEW.build_job_status = 'done' AND NEW.build_job_grasps < (SELECT count(*) FROM grasp g
  WHERE g.scaled_model_id = NEW.scaled_model_id AND g.hand_id = NEW.hand_id)
BEGIN SELECT RAISE(ABORT, 'done build job counting fewer grasps than its scaled model and hand have stored'); END;
)sql";

/// The triggers of `store_triggers`, by name.
inline constexpr std::array<std::string_view, 9> store_trigger_names{
    "build_job_count_kept",  "build_job_done_mark",      "build_job_done_within_its_count",
    "build_job_keeps_its_key", "build_job_pending_without_grasps", "build_job_reopened",
    "grasp_beyond_its_job",  "grasp_keeps_its_job",      "grasp_of_a_pending_job"};

/// The tables every graspdb store has, of any version (`hand_digest` from version 3 on).
inline constexpr std::array<std::string_view, 12> store_tables{
    "alignment",     "alignment_method", "build_job",         "distance_function",
    "grasp",         "grasp_source",     "graspdb_meta",      "hand",
    "neighbor",      "original_model",   "original_model_tag", "scaled_model"};

/// The store's SQL, one literal per statement (the statement cache is keyed by address).
namespace sql {
inline constexpr const char* insert_original_model =
    "INSERT INTO original_model (original_model_id, original_model_name, "
    "original_model_geometry_path, original_model_tags, original_model_grasping_rescale, "
    "original_model_approximate_radius, original_model_center_of_mass, "
    "original_model_principal_axes, original_model_descriptor) VALUES (?,?,?,?,?,?,?,?,?)";
inline constexpr const char* insert_tag =
    "INSERT INTO original_model_tag (original_model_id, original_model_tag_rank, "
    "original_model_tag) VALUES (?,?,?)";
inline constexpr const char* insert_scaled_model =
    "INSERT INTO scaled_model (scaled_model_id, scaled_model_name, scaled_model_scale, "
    "original_model_id, scaled_model_approximate_radius) VALUES (?,?,?,?,?)";
inline constexpr const char* insert_hand = "INSERT INTO hand (hand_id, hand_name) VALUES (?,?)";
inline constexpr const char* hand_id_by_name = "SELECT hand_id FROM hand WHERE hand_name = ?";
inline constexpr const char* hand_name_by_id = "SELECT hand_name FROM hand WHERE hand_id = ?";
inline constexpr const char* insert_hand_digest =
    "INSERT INTO hand_digest (hand_id, hand_digest, hand_digest_dofs) VALUES (?,?,?)";
inline constexpr const char* hand_digests =
    "SELECT hand_id, hand_digest, hand_digest_dofs FROM hand_digest ORDER BY hand_id";
inline constexpr const char* hand_digest_of =
    "SELECT hand_id, hand_digest, hand_digest_dofs FROM hand_digest WHERE hand_id = ?";
inline constexpr const char* insert_grasp_source =
    "INSERT INTO grasp_source (grasp_source_id, grasp_source_name, grasp_source_description) "
    "VALUES (?,?,?)";
inline constexpr const char* grasp_source_id_by_name =
    "SELECT grasp_source_id FROM grasp_source WHERE grasp_source_name = ?";
inline constexpr const char* insert_grasp =
    "INSERT INTO grasp (grasp_id, scaled_model_id, hand_id, grasp_source_id, "
    "grasp_pregrasp_joints, grasp_pregrasp_position, grasp_grasp_joints, grasp_grasp_position, "
    "grasp_contacts, grasp_epsilon_quality, grasp_volume_quality, grasp_energy, "
    "grasp_pregrasp_eigen, grasp_pregrasp_transform, grasp_grasp_transform, "
    "grasp_grasp_joint_angles, grasp_contact_normals, grasp_contact_mu, grasp_contact_links, "
    "grasp_contact_frames) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)";
#define GRASPDB_DETAIL_GRASP_COLUMNS                                                       \
  "SELECT g.grasp_id, g.scaled_model_id, g.hand_id, g.grasp_source_id, h.hand_name, "      \
  "g.grasp_pregrasp_joints, g.grasp_grasp_joints, g.grasp_epsilon_quality, "               \
  "g.grasp_volume_quality, g.grasp_energy, g.grasp_pregrasp_eigen, "                       \
  "g.grasp_pregrasp_transform, g.grasp_grasp_transform, g.grasp_grasp_joint_angles, "      \
  "g.grasp_contacts, g.grasp_contact_normals, g.grasp_contact_mu, g.grasp_contact_links, " \
  "g.grasp_contact_frames FROM grasp g JOIN hand h ON h.hand_id = g.hand_id "
inline constexpr const char* grasps_of = GRASPDB_DETAIL_GRASP_COLUMNS
    "WHERE g.scaled_model_id = ? AND g.hand_id = ? ORDER BY g.grasp_id";
inline constexpr const char* all_grasps = GRASPDB_DETAIL_GRASP_COLUMNS "ORDER BY g.grasp_id";
#undef GRASPDB_DETAIL_GRASP_COLUMNS
inline constexpr const char* insert_distance_function =
    "INSERT INTO distance_function (distance_function_id, distance_function_name, "
    "distance_function_description) VALUES (?,?,?)";
inline constexpr const char* distance_function_id_by_name =
    "SELECT distance_function_id FROM distance_function WHERE distance_function_name = ?";
inline constexpr const char* insert_neighbour =
    "INSERT INTO neighbor (neighbor_id, original_model_id, neighbor_original_model_id, "
    "distance_function_id, neighbor_distance) VALUES (?,?,?,?,?)";
inline constexpr const char* delete_neighbours =
    "DELETE FROM neighbor WHERE original_model_id = ? AND distance_function_id = ?";
inline constexpr const char* neighbours_of =
    "SELECT neighbor_id, original_model_id, neighbor_original_model_id, distance_function_id, "
    "neighbor_distance FROM neighbor WHERE original_model_id = ? AND distance_function_id = ? "
    "ORDER BY neighbor_distance, neighbor_id LIMIT ?";
inline constexpr const char* all_neighbours =
    "SELECT neighbor_id, original_model_id, neighbor_original_model_id, distance_function_id, "
    "neighbor_distance FROM neighbor ORDER BY neighbor_id";
inline constexpr const char* insert_alignment_method =
    "INSERT INTO alignment_method (alignment_method_id, alignment_method_name) VALUES (?,?)";
inline constexpr const char* alignment_method_id_by_name =
    "SELECT alignment_method_id FROM alignment_method WHERE alignment_method_name = ?";
inline constexpr const char* insert_alignment =
    "INSERT INTO alignment (alignment_id, original_model_id, alignment_original_model_id, "
    "alignment_method_id, alignment) VALUES (?,?,?,?,?)";
inline constexpr const char* insert_job =
    "INSERT INTO build_job (build_job_id, scaled_model_id, hand_id, build_job_status, "
    "build_job_seed, build_job_seconds, build_job_grasps, build_job_evaluations) "
    "VALUES (?,?,?,?,?,?,?,?)";
#define GRASPDB_DETAIL_JOB_COLUMNS                                                         \
  "SELECT build_job_id, scaled_model_id, hand_id, build_job_status, build_job_seed, "      \
  "build_job_seconds, build_job_grasps, build_job_evaluations FROM build_job "
inline constexpr const char* job_by_id = GRASPDB_DETAIL_JOB_COLUMNS "WHERE build_job_id = ?";
inline constexpr const char* job_of =
    GRASPDB_DETAIL_JOB_COLUMNS "WHERE scaled_model_id = ? AND hand_id = ?";
inline constexpr const char* jobs = GRASPDB_DETAIL_JOB_COLUMNS "ORDER BY build_job_id";
inline constexpr const char* pending_jobs =
    GRASPDB_DETAIL_JOB_COLUMNS "WHERE build_job_status = 'pending' ORDER BY build_job_id";
#undef GRASPDB_DETAIL_JOB_COLUMNS
inline constexpr const char* complete_job =
    "UPDATE build_job SET build_job_status = 'done', build_job_seconds = ?, "
    "build_job_grasps = ?, build_job_evaluations = ?, build_job_digest = ? WHERE build_job_id = ?";
inline constexpr const char* count_grasps_of =
    "SELECT count(*) FROM grasp WHERE scaled_model_id = ? AND hand_id = ?";
inline constexpr const char* job_digest_of =
    "SELECT build_job_digest FROM build_job WHERE build_job_id = ?";
inline constexpr const char* set_job_digest =
    "UPDATE build_job SET build_job_digest = ? WHERE build_job_id = ?";
inline constexpr const char* undigested_done_jobs =
    "SELECT build_job_id FROM build_job WHERE build_job_status = 'done' AND "
    "build_job_digest IS NULL ORDER BY build_job_id";
inline constexpr const char* pending_jobs_with_grasps =
    "SELECT j.build_job_id, count(*) FROM build_job j JOIN grasp g ON g.scaled_model_id = "
    "j.scaled_model_id AND g.hand_id = j.hand_id WHERE j.build_job_status = 'pending' "
    "GROUP BY j.build_job_id ORDER BY j.build_job_id";
/// A job's grasps' ids and value columns (schema order), by grasp id.
inline constexpr const char* job_grasp_values =
    "SELECT g.grasp_id, g.grasp_pregrasp_joints, g.grasp_pregrasp_position, "
    "g.grasp_grasp_joints, g.grasp_grasp_position, g.grasp_contacts, g.grasp_epsilon_quality, "
    "g.grasp_volume_quality, g.grasp_energy, g.grasp_pregrasp_eigen, "
    "g.grasp_pregrasp_transform, g.grasp_grasp_transform, g.grasp_grasp_joint_angles, "
    "g.grasp_contact_normals, g.grasp_contact_mu, g.grasp_contact_links, "
    "g.grasp_contact_frames FROM build_job j JOIN grasp g ON g.scaled_model_id = "
    "j.scaled_model_id AND g.hand_id = j.hand_id WHERE j.build_job_id = ? ORDER BY g.grasp_id";
#define GRASPDB_DETAIL_MODEL_COLUMNS                                                        \
  "SELECT original_model_id, original_model_name, original_model_geometry_path, "           \
  "original_model_tags, original_model_grasping_rescale, original_model_approximate_radius, " \
  "original_model_center_of_mass, original_model_principal_axes, original_model_descriptor " \
  "FROM original_model "
inline constexpr const char* original_models =
    GRASPDB_DETAIL_MODEL_COLUMNS "ORDER BY original_model_id";
inline constexpr const char* original_model_by_name =
    GRASPDB_DETAIL_MODEL_COLUMNS "WHERE original_model_name = ?";
inline constexpr const char* original_model_by_id =
    GRASPDB_DETAIL_MODEL_COLUMNS "WHERE original_model_id = ?";
#undef GRASPDB_DETAIL_MODEL_COLUMNS
inline constexpr const char* models_by_tag =
    "SELECT DISTINCT original_model_id FROM original_model_tag WHERE original_model_tag = ? "
    "ORDER BY original_model_id";
#define GRASPDB_DETAIL_SCALED_COLUMNS                                                       \
  "SELECT scaled_model_id, scaled_model_name, scaled_model_scale, original_model_id, "      \
  "scaled_model_approximate_radius FROM scaled_model "
inline constexpr const char* scaled_models =
    GRASPDB_DETAIL_SCALED_COLUMNS "ORDER BY scaled_model_id";
inline constexpr const char* scaled_models_of = GRASPDB_DETAIL_SCALED_COLUMNS
    "WHERE original_model_id = ? ORDER BY scaled_model_approximate_radius, scaled_model_id";
inline constexpr const char* scaled_model_by_id =
    GRASPDB_DETAIL_SCALED_COLUMNS "WHERE scaled_model_id = ?";
#undef GRASPDB_DETAIL_SCALED_COLUMNS
inline constexpr const char* hands = "SELECT hand_id, hand_name FROM hand ORDER BY hand_id";
inline constexpr const char* grasp_sources =
    "SELECT grasp_source_id, grasp_source_name, grasp_source_description FROM grasp_source "
    "ORDER BY grasp_source_id";
inline constexpr const char* distance_functions =
    "SELECT distance_function_id, distance_function_name, distance_function_description "
    "FROM distance_function ORDER BY distance_function_id";
inline constexpr const char* alignment_methods =
    "SELECT alignment_method_id, alignment_method_name FROM alignment_method "
    "ORDER BY alignment_method_id";
inline constexpr const char* alignments =
    "SELECT alignment_id, original_model_id, alignment_original_model_id, alignment_method_id, "
    "alignment FROM alignment ORDER BY alignment_id";
inline constexpr const char* meta_value =
    "SELECT graspdb_meta_value FROM graspdb_meta WHERE graspdb_meta_key = ?";
inline constexpr const char* set_meta =
    "INSERT OR REPLACE INTO graspdb_meta (graspdb_meta_key, graspdb_meta_value) VALUES (?,?)";
inline constexpr const char* meta_entries =
    "SELECT graspdb_meta_key, graspdb_meta_value FROM graspdb_meta ORDER BY graspdb_meta_key";
inline constexpr const char* count_original_models = "SELECT count(*) FROM original_model";
inline constexpr const char* count_scaled_models = "SELECT count(*) FROM scaled_model";
inline constexpr const char* count_hands = "SELECT count(*) FROM hand";
inline constexpr const char* count_grasps = "SELECT count(*) FROM grasp";
inline constexpr const char* count_jobs_done =
    "SELECT count(*) FROM build_job WHERE build_job_status = 'done'";
inline constexpr const char* count_jobs_pending =
    "SELECT count(*) FROM build_job WHERE build_job_status = 'pending'";
inline constexpr const char* sum_job_seconds =
    "SELECT total(build_job_seconds) FROM build_job WHERE build_job_status = 'done'";
inline constexpr const char* grasps_per_hand =
    "SELECT h.hand_name, (SELECT count(*) FROM grasp g WHERE g.hand_id = h.hand_id) FROM hand h "
    "ORDER BY h.hand_name";
}  // namespace sql

/// `{tag0,tag1,...}` (tags hold no commas, braces or whitespace: the store checks).
inline std::string tags_text(const std::vector<std::string>& tags) {
  std::string out = "{";
  for (std::size_t i = 0; i < tags.size(); ++i) {
    if (i) out += ',';
    out += tags[i];
  }
  return out + "}";
}

/// The tags of `{tag0,...}`; nullopt when malformed.
inline std::optional<std::vector<std::string>> parse_tags(std::string_view text) {
  const auto elements = brace_elements(text);
  if (!elements) return std::nullopt;
  return std::vector<std::string>(elements->begin(), elements->end());
}

inline const char* status_text(JobStatus status) noexcept {
  return status == JobStatus::done ? "done" : "pending";
}

/// The grasp's columns from `grasp_pregrasp_joints` on, in `sql::insert_grasp`'s order.
inline void bind_grasp_columns(SqliteQuery& q, const Grasp& g) {
  const auto texts = grasp_column_texts(g);
  const double reals[3] = {g.epsilon, g.volume, g.energy};
  for (std::size_t i = 0; i < grasp_value_columns; ++i) {
    if (is_real_grasp_column(i)) {
      q.bind(reals[i - 5]);
    } else {
      q.bind(texts[i]);
    }
  }
}

/// What the bytes of a store file say before SQLite opens it.
struct SqliteFileState {
  /// False for a missing or empty file.
  bool exists = false;
  /// The header's read/write versions are 2: the file is in WAL mode.
  bool wal = false;
  /// A non-empty `-wal` file lies beside it.
  bool has_log = false;
};

/// Checks the file's bytes before SQLite sees it: the SQLite header, and (when no write-ahead
/// log lies beside it) a size that holds every page the header counts.
inline SqliteFileState check_sqlite_file(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) return {};
  if (std::filesystem::is_directory(status)) {
    throw Error(file.string(), "", "is a directory, not a graspdb store");
  }
  // A log or journal beside the file means a writer may be at work (or was killed): the file
  // may be mid-checkpoint, page 1 already counting pages the log still holds, and SQLite
  // recovers that, so only a file alone is judged by its size. The log is looked for first,
  // then the header read, then the size: a writer that starts meanwhile only adds pages.
  SqliteFileState state;
  const auto non_empty = [&](const std::string& sidecar) {
    return std::filesystem::exists(sidecar, ec) && std::filesystem::file_size(sidecar, ec) > 0;
  };
  state.has_log = non_empty(file.string() + "-wal");
  const bool has_journal = non_empty(file.string() + "-journal");
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 100> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw Error(file.string(), "", "cannot read its size: " + ec.message());
  if (size == 0) return {};
  if (!in || static_cast<std::uintmax_t>(in.gcount()) < header.size() ||
      std::string_view(reinterpret_cast<const char*>(header.data()), 16) !=
          std::string_view("SQLite format 3\0", 16)) {
    throw Error(file.string(), "", "not an SQLite database (no SQLite header)");
  }
  const std::uint32_t page_field = (std::uint32_t{header[16]} << 8) | header[17];
  const std::uint64_t page_size = page_field == 1 ? 65536 : page_field;
  const std::uint64_t pages = (std::uint64_t{header[28]} << 24) | (std::uint64_t{header[29]} << 16) |
                              (std::uint64_t{header[30]} << 8) | header[31];
  if (page_size < 512 || (page_size & (page_size - 1)) != 0) {
    throw Error(file.string(), "header", "corrupt SQLite file: bad page size " +
                                             std::to_string(page_size));
  }
  state.exists = true;
  state.wal = header[18] == 2 && header[19] == 2;
  if (!state.has_log && !has_journal && (size % page_size != 0 || size < pages * page_size)) {
    throw Error(file.string(), "", "truncated SQLite file: " + std::to_string(size) +
                                       " bytes, its header counts " + std::to_string(pages) +
                                       " pages of " + std::to_string(page_size) + " bytes");
  }
  return state;
}

/// An integer result of a one-row pragma or query; corrupt files turn into `Error`.
inline std::int64_t query_integer(SqliteConnection& c, const char* sql) {
  SqliteQuery q(c, sql);
  if (!q.step()) return 0;
  return q.integer(0);
}

/// The `file:` URI of `file` for a read-only open (`mode=ro`; `immutable=1` also skips the
/// locking and shared memory a read-only medium cannot hold).
inline std::string read_only_uri(const std::filesystem::path& file, bool immutable) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string uri = "file:";
  for (const char ch : std::filesystem::absolute(file).lexically_normal().string()) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += hex[c >> 4];
      uri += hex[c & 15];
    }
  }
  return uri + (immutable ? "?mode=ro&immutable=1" : "?mode=ro");
}

/// Opens an SQLite connection to `file` (`uri`: a `file:` URI instead of the path).
inline std::unique_ptr<SqliteConnection> connect(const std::filesystem::path& file,
                                                 const std::string& name, int flags) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(name.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    std::string reason = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close_v2(db);
    throw Error(file.string(), "", "cannot open: " + reason);
  }
  sqlite3_busy_timeout(db, 5000);
  sqlite3_extended_result_codes(db, 1);
  return std::make_unique<SqliteConnection>(file, db);
}

/// Opens `file` read-only without writing beside it: a store in rollback-journal mode (every
/// store a graspdb writer closed) needs nothing more; a store left in WAL mode needs its
/// `-shm` file, and where that cannot be created (a read-only directory or medium) and no
/// write-ahead log is pending, the file is opened as immutable (no writer can be at work
/// where nothing can be written).
inline std::unique_ptr<SqliteConnection> connect_read_only(const std::filesystem::path& file,
                                                           const SqliteFileState& state) {
  constexpr int flags = SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
  auto c = connect(file, read_only_uri(file, false), flags);
  if (sqlite3_exec(c->db(), "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) == SQLITE_OK) {
    return c;
  }
  const int code = sqlite3_errcode(c->db()) & 0xff;
  if (state.wal && (code == SQLITE_CANTOPEN || code == SQLITE_READONLY)) {
    if (!state.has_log) return connect(file, read_only_uri(file, true), flags);
    throw Error(file.string(), "",
                "cannot be read here: it is in WAL mode with a pending write-ahead log (-wal) and "
                "its directory cannot be written; open it once where it can be written");
  }
  return c;  // the next query reports the failure
}

/// Creates the schema in an empty database, inside one `BEGIN IMMEDIATE` transaction that
/// looks again: of two processes creating the same file at once, the second finds the
/// first's store and leaves it be.
inline void create_schema_if_empty(SqliteConnection& c) {
  SqliteAtomic atomic(c);
  if (query_integer(c, "SELECT count(*) FROM sqlite_master") == 0 &&
      query_integer(c, "PRAGMA application_id") == 0 && query_integer(c, "PRAGMA user_version") == 0) {
    c.execute(store_schema);
    c.execute(store_triggers);
    c.execute(hand_digest_schema);
    c.execute("PRAGMA application_id = " + std::to_string(store_application_id));
    c.execute("PRAGMA user_version = " + std::to_string(store_schema_version));
    c.execute("INSERT INTO graspdb_meta VALUES ('schema_version', '" +
              std::to_string(store_schema_version) + "')");
  }
  atomic.commit();
}

/// The content digest of build job `job_id` from the rows the store holds now (see
/// `database/job_digest.hpp`).
inline std::string stored_rows_digest(SqliteConnection& c, std::int64_t job_id) {
  JobDigest digest;
  SqliteQuery q(c, sql::job_grasp_values);
  q.bind(job_id);
  while (q.step()) {
    for (std::size_t i = 0; i < grasp_value_columns; ++i) {
      const int column = static_cast<int>(i) + 1;
      const int type = q.type(column);
      if (is_real_grasp_column(i) && (type == SQLITE_FLOAT || type == SQLITE_INTEGER)) {
        digest.add_column(q.real(column));
      } else {
        digest.add_column(q.text(column));
      }
    }
    digest.end_grasp();
  }
  return digest.text();
}

/// Stores the digest of every done job without one, computed from its stored rows. Returns
/// how many jobs it digested.
inline std::size_t fill_job_digests(SqliteConnection& c) {
  std::vector<std::int64_t> jobs;
  {
    SqliteQuery q(c, sql::undigested_done_jobs);
    while (q.step()) jobs.push_back(q.integer(0));
  }
  for (const std::int64_t job : jobs) {
    const std::string digest = stored_rows_digest(c, job);
    SqliteQuery q(c, sql::set_job_digest);
    q.bind(digest).bind(job).run();
  }
  return jobs.size();
}

/// Migrates an older store to the current version in one transaction (looking again inside
/// it, so two processes migrating at once do it once): from version 1, adds
/// `build_job_digest`, the triggers, and the digests of the done jobs as their grasps are
/// stored now; from version 2 (and 1), adds the empty `hand_digest` table.
inline void migrate_store(SqliteConnection& c) {
  SqliteAtomic atomic(c);
  const std::int64_t version = query_integer(c, "PRAGMA user_version");
  if (version < store_schema_version) {
    if (version < 2) {
      c.execute("ALTER TABLE build_job ADD COLUMN build_job_digest TEXT");
      c.execute(store_triggers);
      fill_job_digests(c);
    }
    c.execute(hand_digest_schema);
    c.execute("UPDATE graspdb_meta SET graspdb_meta_value = '" + std::to_string(store_schema_version) +
              "' WHERE graspdb_meta_key = 'schema_version'");
    c.execute("PRAGMA user_version = " + std::to_string(store_schema_version));
  }
  atomic.commit();
}

/// Switches a writable connection to WAL mode. The switch needs a moment alone with the file
/// and SQLite does not wait for it (another process may be opening or closing it, switching
/// modes too), so a busy file is retried for up to 5 s.
inline void switch_to_wal(SqliteConnection& c) {
  for (int attempt = 0;; ++attempt) {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(c.db(), "PRAGMA journal_mode = WAL", -1, &stmt, nullptr);
    std::string mode;
    if (rc == SQLITE_OK) {
      rc = sqlite3_step(stmt);
      if (rc == SQLITE_ROW) {
        const auto* text = sqlite3_column_text(stmt, 0);
        mode = text ? reinterpret_cast<const char*>(text) : "";
        rc = SQLITE_OK;
      }
    }
    sqlite3_finalize(stmt);
    if (rc == SQLITE_OK && mode == "wal") return;
    if ((rc & 0xff) != SQLITE_BUSY && (rc & 0xff) != SQLITE_LOCKED && rc != SQLITE_OK) {
      c.fail("switching to WAL mode");
    }
    if (attempt == 500) throw Error(c.path().string(), "", "cannot switch to WAL mode (busy)");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

/// Opens `file` as a graspdb store (see `SqliteStore::open`).
inline std::unique_ptr<SqliteConnection> open_store_connection(const std::filesystem::path& file,
                                                               bool read_only, bool create) {
  const SqliteFileState state = check_sqlite_file(file);
  if (!state.exists && !create) {
    std::error_code ec;
    throw Error(file.string(), "",
                std::filesystem::exists(file, ec) ? "empty file, not a graspdb store"
                                                  : "no such file");
  }
  std::unique_ptr<SqliteConnection> c =
      read_only ? connect_read_only(file, state)
                : connect(file, file.string(), SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0));
  sqlite3* db = c->db();
  try {
    c->execute("PRAGMA foreign_keys = ON");
    // One read transaction, so the three reads see one state of a file another process is
    // creating at the same moment.
    const auto inspect = [&](std::int64_t& application, std::int64_t& version,
                             std::vector<std::string>& tables) {
      // A failure leaves the transaction to the connection's close (which rolls it back), so
      // SQLite's error code still says why.
      c->execute("BEGIN");
      application = query_integer(*c, "PRAGMA application_id");
      version = query_integer(*c, "PRAGMA user_version");
      tables.clear();
      {
        SqliteQuery q(*c, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
        while (q.step()) tables.push_back(q.text(0));
      }
      c->execute("COMMIT");
    };
    std::int64_t application = 0, version = 0;
    std::vector<std::string> tables;
    inspect(application, version, tables);
    if (tables.empty() && application == 0 && version == 0) {
      if (!create) throw Error(file.string(), "", "an empty SQLite database, not a graspdb store");
      create_schema_if_empty(*c);
      inspect(application, version, tables);
    }
    if (application != store_application_id) {
      std::string listed;
      for (std::size_t i = 0; i < tables.size() && i < 6; ++i) listed += (i ? ", " : "") + tables[i];
      if (tables.size() > 6) listed += ", ...";
      throw Error(file.string(), "",
                  "an SQLite database that is not a graspdb store (application_id " +
                      std::to_string(application) + ", tables: " +
                      (listed.empty() ? std::string("none") : listed) + ")");
    }
    if (version < oldest_store_schema_version || version > store_schema_version) {
      throw Error(file.string(), "", "graspdb store of schema version " + std::to_string(version) +
                                         "; this graspdb reads versions " +
                                         std::to_string(oldest_store_schema_version) + " to " +
                                         std::to_string(store_schema_version));
    }
    std::vector<std::string_view> required(store_tables.begin(), store_tables.end());
    if (version >= 3) required.push_back("hand_digest");
    for (std::string_view table : required) {
      if (std::find(tables.begin(), tables.end(), table) == tables.end()) {
        throw Error(file.string(), "", "graspdb store without its table '" + std::string(table) +
                                           "' (damaged)");
      }
    }
    {
      SqliteQuery q(*c, "SELECT graspdb_meta_value FROM graspdb_meta WHERE graspdb_meta_key = "
                        "'schema_version'");
      if (!q.step() || q.text(0) != std::to_string(version)) {
        throw Error(file.string(), "graspdb_meta",
                    "schema_version missing or not " + std::to_string(version) +
                        " (PRAGMA user_version)");
      }
    }
    if (version >= 2) {
      std::vector<std::string> triggers;
      {
        SqliteQuery q(*c, "SELECT name FROM sqlite_master WHERE type = 'trigger'");
        while (q.step()) triggers.push_back(q.text(0));
      }
      for (std::string_view trigger : store_trigger_names) {
        if (std::find(triggers.begin(), triggers.end(), trigger) == triggers.end()) {
          throw Error(file.string(), "", "graspdb store without its trigger '" +
                                             std::string(trigger) + "' (damaged)");
        }
      }
    }
    if (!read_only) {
      switch_to_wal(*c);
      c->leave_rollback_journal(true);
      if (version < store_schema_version) migrate_store(*c);
    }
    if (!read_only) c->execute("PRAGMA synchronous = NORMAL");
  } catch (const Error& e) {
    const int code = sqlite3_errcode(db) & 0xff;
    if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB) {
      throw Error(file.string(), "", std::string("corrupt SQLite file: ") + sqlite3_errmsg(db));
    }
    throw;
  }
  return c;
}

}  // namespace graspdb::detail
