#pragma once
/// \file
/// The SQLite store's schema (version 1), its SQL statements, the column encodings shared by
/// reading and writing, and the checks that open a file as a graspdb store or refuse it.

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/detail/sqlite.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb::detail {

/// The schema version (`PRAGMA user_version` and `graspdb_meta.schema_version`).
inline constexpr int store_schema_version = 1;
/// `PRAGMA application_id` of a graspdb store: "GRDB".
inline constexpr std::int64_t store_application_id = 0x47524442;
/// The CGDB's leading type codes: SPACE_COMPLETE for positions, POSE_DOF for joints.
inline constexpr int space_complete_code = 0;
inline constexpr int pose_dof_code = 5;

/// The schema, version 1. Column names follow the CGDB (every column prefixed with its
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
  UNIQUE (scaled_model_id, hand_id));
CREATE INDEX build_job_by_status ON build_job(build_job_status, build_job_id);
)sql";

/// The tables a graspdb store has (anything else makes a file foreign).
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
    "build_job_grasps = ?, build_job_evaluations = ? WHERE build_job_id = ?";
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

/// A grasp's contacts as the flat arrays of the `grasp_contacts` (points, the CGDB's column)
/// and graspdb's `grasp_contact_*` columns: normals, friction, links, frames (row-major).
struct ContactColumns {
  std::vector<double> points, normals, mus, links, frames;
};

inline ContactColumns contact_columns(const std::vector<Contact>& contacts) {
  ContactColumns out;
  for (const Contact& c : contacts) {
    out.points.insert(out.points.end(), c.point.data(), c.point.data() + 3);
    out.normals.insert(out.normals.end(), c.normal.data(), c.normal.data() + 3);
    out.mus.push_back(c.mu);
    out.links.push_back(static_cast<double>(c.link));
    const std::vector<double> f = matrix_rows(c.frame);
    out.frames.insert(out.frames.end(), f.begin(), f.end());
  }
  return out;
}

/// The grasp's columns from `grasp_pregrasp_joints` on, in `sql::insert_grasp`'s order.
inline void bind_grasp_columns(SqliteQuery& q, const Grasp& g) {
  q.bind(brace(g.pregrasp_dofs, pose_dof_code));
  q.bind(brace(pose_position(g.pregrasp_pose), space_complete_code));
  q.bind(brace(g.grasp_dofs, pose_dof_code));
  q.bind(brace(pose_position(g.grasp_pose), space_complete_code));
  const ContactColumns c = contact_columns(g.contacts);
  q.bind(brace(c.points));
  q.bind(g.epsilon).bind(g.volume).bind(g.energy);
  q.bind(brace(g.pregrasp_eigen));
  q.bind(brace(pose_rows(g.pregrasp_pose)));
  q.bind(brace(pose_rows(g.grasp_pose)));
  q.bind(brace(g.grasp_joints));
  q.bind(brace(c.normals)).bind(brace(c.mus)).bind(brace(c.links)).bind(brace(c.frames));
}

/// Checks the file's bytes before SQLite sees it: the SQLite header, and (when no write-ahead
/// log lies beside it) a size that holds every page the header counts. Returns false for a
/// missing or empty file.
inline bool check_sqlite_file(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) return false;
  if (std::filesystem::is_directory(status)) {
    throw Error(file.string(), "", "is a directory, not a graspdb store");
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw Error(file.string(), "", "cannot read its size: " + ec.message());
  if (size == 0) return false;
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 100> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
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
  // With a write-ahead log beside it, the file may be mid-checkpoint (page 1 already counts
  // pages the log still holds): SQLite recovers that, so only a file alone is judged by size.
  const std::filesystem::path wal = file.string() + "-wal";
  const bool has_log = std::filesystem::exists(wal, ec) && std::filesystem::file_size(wal, ec) > 0;
  if (!has_log && (size % page_size != 0 || size < pages * page_size)) {
    throw Error(file.string(), "", "truncated SQLite file: " + std::to_string(size) +
                                       " bytes, its header counts " + std::to_string(pages) +
                                       " pages of " + std::to_string(page_size) + " bytes");
  }
  return true;
}

/// An integer result of a one-row pragma or query; corrupt files turn into `Error`.
inline std::int64_t query_integer(SqliteConnection& c, const char* sql) {
  SqliteQuery q(c, sql);
  if (!q.step()) return 0;
  return q.integer(0);
}

/// Opens `file` as a graspdb store (see `SqliteStore::open`).
inline std::unique_ptr<SqliteConnection> open_store_connection(const std::filesystem::path& file,
                                                               bool read_only, bool create) {
  const bool exists = check_sqlite_file(file);
  if (!exists && !create) {
    std::error_code ec;
    throw Error(file.string(), "",
                std::filesystem::exists(file, ec) ? "empty file, not a graspdb store"
                                                  : "no such file");
  }
  sqlite3* db = nullptr;
  const int flags = (read_only ? SQLITE_OPEN_READONLY
                               : SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0)) |
                    SQLITE_OPEN_NOMUTEX;
  const int rc = sqlite3_open_v2(file.string().c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string reason = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close_v2(db);
    throw Error(file.string(), "", "cannot open: " + reason);
  }
  auto c = std::make_unique<SqliteConnection>(file, db);
  sqlite3_busy_timeout(db, 5000);
  sqlite3_extended_result_codes(db, 1);
  try {
    c->execute("PRAGMA foreign_keys = ON");
    const std::int64_t application = query_integer(*c, "PRAGMA application_id");
    const std::int64_t version = query_integer(*c, "PRAGMA user_version");
    std::vector<std::string> tables;
    {
      SqliteQuery q(*c, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
      while (q.step()) tables.push_back(q.text(0));
    }
    if (tables.empty() && application == 0 && version == 0) {
      if (!create) throw Error(file.string(), "", "an empty SQLite database, not a graspdb store");
      c->execute("PRAGMA journal_mode = WAL");
      SqliteAtomic atomic(*c);
      c->execute(store_schema);
      c->execute("PRAGMA application_id = " + std::to_string(store_application_id));
      c->execute("PRAGMA user_version = " + std::to_string(store_schema_version));
      c->execute("INSERT INTO graspdb_meta VALUES ('schema_version', '" +
                 std::to_string(store_schema_version) + "')");
      atomic.commit();
    } else {
      if (application != store_application_id) {
        std::string listed;
        for (std::size_t i = 0; i < tables.size() && i < 6; ++i) listed += (i ? ", " : "") + tables[i];
        if (tables.size() > 6) listed += ", ...";
        throw Error(file.string(), "",
                    "an SQLite database that is not a graspdb store (application_id " +
                        std::to_string(application) + ", tables: " +
                        (listed.empty() ? std::string("none") : listed) + ")");
      }
      if (version != store_schema_version) {
        throw Error(file.string(), "", "graspdb store of schema version " +
                                           std::to_string(version) + "; this graspdb reads version " +
                                           std::to_string(store_schema_version));
      }
      for (std::string_view table : store_tables) {
        if (std::find(tables.begin(), tables.end(), table) == tables.end()) {
          throw Error(file.string(), "", "graspdb store without its table '" +
                                             std::string(table) + "' (damaged)");
        }
      }
      {
        SqliteQuery q(*c, "SELECT graspdb_meta_value FROM graspdb_meta WHERE graspdb_meta_key = "
                          "'schema_version'");
        if (!q.step() || q.text(0) != std::to_string(store_schema_version)) {
          throw Error(file.string(), "graspdb_meta",
                      "schema_version missing or not " + std::to_string(store_schema_version));
        }
      }
      if (!read_only) {
        SqliteQuery q(*c, "PRAGMA journal_mode = WAL");
        if (!q.step() || q.text(0) != "wal") {
          throw Error(file.string(), "", "cannot switch to WAL mode");
        }
      }
    }
    if (!read_only) c->execute("PRAGMA synchronous = NORMAL");
  } catch (const Error& e) {
    const int code = sqlite3_errcode(db) & 0xff;
    if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB) {
      throw Error(file.string(), "", "corrupt SQLite file: " + e.reason());
    }
    throw;
  }
  return c;
}

}  // namespace graspdb::detail
