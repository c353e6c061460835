#pragma once
/// \file
/// `check_store`: everything a graspdb store promises, checked against the file (`graspdb
/// check`). Opening a store reads only its header and schema; this reads all of it:
///
/// - integrity: SQLite's `PRAGMA integrity_check` (pages, b-trees, index contents) and
///   `PRAGMA foreign_key_check`;
/// - schema: every table's columns, the indexes and (version 2 on) the triggers are those this
///   graspdb creates for the file's version, nothing else is there, and the meta schema
///   version is the file's;
/// - rows: every array column parses with its length (poses 12 values, positions the CGDB's
///   `{0,x,y,z,qw,qx,qy,qz}`, joints `{5,...}`, contacts of one count across their columns),
///   the reals are finite, a grasp's CGDB position columns agree with its pose matrices, a
///   model's tag rows are its tags, a recorded hand digest is 16 hex digits with the DOF count
///   of the hand's grasps, and with build settings stored each job's seed is the one
///   `job_seed` derives from them;
/// - jobs: a pending job has no grasps, a done job exactly the grasps it counts, and (version
///   2) each done job's digest (`database/job_digest.hpp`) equals the digest of its grasps as
///   stored now, so a changed digit in any stored grasp value is found and its job named.
///
/// Every problem names its table, row id and column where there is one. The checks after a
/// failing integrity check still run where SQLite can read; a check SQLite cannot finish is
/// itself a problem.

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/build_jobs.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/detail/sqlite_schema.hpp"
#include "graspdb/database/job_digest.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb {

/// One problem `check_store` found.
struct StoreProblem {
  /// Which check: "integrity", "foreign_key", "schema", "row", "job" or "digest".
  std::string check;
  /// The table concerned; empty for the file as a whole.
  std::string table;
  /// The row's id (its primary key or rowid); 0 when no row.
  std::int64_t row = 0;
  /// The column concerned; empty for the row (or table) as a whole.
  std::string column;
  /// What is wrong.
  std::string message;
};

/// What `check_store` read and found.
struct StoreCheck {
  /// The file's schema version.
  int schema_version = 0;
  /// Rows read: grasps and build jobs; done jobs whose digest was compared.
  std::int64_t grasps = 0;
  std::int64_t jobs = 0;
  std::int64_t digests_checked = 0;
  /// Things worth knowing that are not problems (a version-1 store has no digests).
  std::vector<std::string> notes;
  /// The problems, in check order (at most `max_problems`; `truncated` when more were found).
  std::vector<StoreProblem> problems;
  bool truncated = false;

  bool sound() const noexcept { return problems.empty(); }
};

namespace detail {

/// Collects problems up to a limit.
class ProblemList {
 public:
  ProblemList(StoreCheck& out, std::size_t limit) : out_(&out), limit_(limit) {}
  void add(std::string check, std::string table, std::int64_t row, std::string column,
           std::string message) {
    if (out_->problems.size() >= limit_) {
      out_->truncated = true;
      return;
    }
    out_->problems.push_back({std::move(check), std::move(table), row, std::move(column),
                              std::move(message)});
  }

 private:
  StoreCheck* out_;
  std::size_t limit_;
};

/// One ad-hoc query (not cached): `step()` then the column readers.
class CheckQuery {
 public:
  CheckQuery(SqliteConnection& c, const std::string& sql) : c_(&c) {
    if (sqlite3_prepare_v2(c.db(), sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      c.fail("preparing \"" + sql_excerpt(sql) + "\"");
    }
  }
  CheckQuery(const CheckQuery&) = delete;
  CheckQuery& operator=(const CheckQuery&) = delete;
  ~CheckQuery() { sqlite3_finalize(stmt_); }
  CheckQuery& bind(std::int64_t v) {
    sqlite3_bind_int64(stmt_, ++index_, v);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    c_->fail("reading");
  }
  int type(int i) const { return sqlite3_column_type(stmt_, i); }
  std::int64_t integer(int i) const { return sqlite3_column_int64(stmt_, i); }
  double real(int i) const { return sqlite3_column_double(stmt_, i); }
  std::string text(int i) const {
    const auto* p = sqlite3_column_text(stmt_, i);
    return p ? std::string(reinterpret_cast<const char*>(p),
                           static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)))
             : std::string();
  }

 private:
  SqliteConnection* c_;
  sqlite3_stmt* stmt_ = nullptr;
  int index_ = 0;
};

/// A table's columns as "name type notnull pk" lines.
inline std::vector<std::string> table_columns(SqliteConnection& c, std::string_view table) {
  std::vector<std::string> out;
  CheckQuery q(c, "PRAGMA table_info(" + std::string(table) + ")");
  while (q.step()) {
    out.push_back(q.text(1) + " " + q.text(2) + " " + std::to_string(q.integer(3)) + " " +
                  std::to_string(q.integer(5)));
  }
  return out;
}

/// The named indexes and triggers (type, name -> SQL), sqlite's own indexes left out.
inline std::map<std::pair<std::string, std::string>, std::string> schema_objects(SqliteConnection& c) {
  std::map<std::pair<std::string, std::string>, std::string> out;
  CheckQuery q(c, "SELECT type, name, sql FROM sqlite_master WHERE type IN ('index', 'trigger', "
                  "'table', 'view') AND sql IS NOT NULL");
  while (q.step()) out[{q.text(0), q.text(1)}] = q.text(0) == "table" ? "" : q.text(2);
  return out;
}

inline void check_schema(SqliteConnection& c, int version, ProblemList& problems) {
  sqlite3* memory = nullptr;
  if (sqlite3_open(":memory:", &memory) != SQLITE_OK) {
    sqlite3_close(memory);
    throw Error("check", "", "cannot open an in-memory database");
  }
  SqliteConnection expected(":memory:", memory);
  expected.execute(store_schema);
  if (version >= 2) {
    expected.execute(store_triggers);
  } else {
    expected.execute("ALTER TABLE build_job DROP COLUMN build_job_digest");
  }
  std::vector<std::string_view> tables(store_tables.begin(), store_tables.end());
  if (version >= 3) {
    expected.execute(hand_digest_schema);
    tables.push_back("hand_digest");
  }
  for (std::string_view table : tables) {
    const auto want = table_columns(expected, table);
    const auto have = table_columns(c, table);
    if (want != have) {
      std::string listed;
      for (const std::string& column : have) listed += (listed.empty() ? "" : ", ") + column;
      problems.add("schema", std::string(table), 0, "",
                   "its columns are not graspdb's (name type notnull pk: " + listed + ")");
    }
  }
  const auto want = schema_objects(expected);
  const auto have = schema_objects(c);
  for (const auto& [key, sql] : want) {
    const auto it = have.find(key);
    if (it == have.end()) {
      problems.add("schema", "", 0, "", key.first + " '" + key.second + "' is missing");
    } else if (it->second != sql) {
      problems.add("schema", "", 0, "", key.first + " '" + key.second + "' is not graspdb's");
    }
  }
  for (const auto& [key, sql] : have) {
    if (!want.count(key)) problems.add("schema", "", 0, "", key.first + " '" + key.second + "' is not graspdb's");
  }
}

/// The value columns of the grasp table, in schema order (`database/job_digest.hpp`).
inline constexpr std::array<const char*, grasp_value_columns> grasp_value_column_names{
    "grasp_pregrasp_joints",    "grasp_pregrasp_position",  "grasp_grasp_joints",
    "grasp_grasp_position",     "grasp_contacts",           "grasp_epsilon_quality",
    "grasp_volume_quality",     "grasp_energy",             "grasp_pregrasp_eigen",
    "grasp_pregrasp_transform", "grasp_grasp_transform",    "grasp_grasp_joint_angles",
    "grasp_contact_normals",    "grasp_contact_mu",         "grasp_contact_links",
    "grasp_contact_frames"};

inline void check_grasp_rows(SqliteConnection& c, StoreCheck& out, ProblemList& problems) {
  std::string sql = "SELECT grasp_id";
  for (const char* column : grasp_value_column_names) sql += std::string(", ") + column;
  CheckQuery q(c, sql + " FROM grasp ORDER BY grasp_id");
  while (q.step()) {
    ++out.grasps;
    const std::int64_t id = q.integer(0);
    std::array<std::optional<std::vector<double>>, grasp_value_columns> values;
    bool readable = true;
    for (std::size_t i = 0; i < grasp_value_columns; ++i) {
      const int column = static_cast<int>(i) + 1;
      const char* name = grasp_value_column_names[i];
      if (is_real_grasp_column(i)) {
        const int type = q.type(column);
        if ((type != SQLITE_FLOAT && type != SQLITE_INTEGER) || !std::isfinite(q.real(column))) {
          problems.add("row", "grasp", id, name, "not a finite number: " + quoted_excerpt(q.text(column)));
        }
        continue;
      }
      const std::string text = q.text(column);
      std::optional<int> code;
      if (i == 0 || i == 2) code = pose_dof_code;
      if (i == 1 || i == 3) code = space_complete_code;
      values[i] = parse_brace(text, code);
      const std::size_t expected = (i == 1 || i == 3) ? 7 : (i == 9 || i == 10) ? 12 : 0;
      if (!values[i] || (expected != 0 && values[i]->size() != expected)) {
        problems.add("row", "grasp", id, name, "malformed array " + quoted_excerpt(text));
        readable = false;
      }
    }
    if (!readable) continue;
    const std::size_t n = values[13]->size();
    if (values[4]->size() != 3 * n || values[12]->size() != 3 * n || values[14]->size() != n ||
        values[15]->size() != 9 * n) {
      problems.add("row", "grasp", id, "grasp_contacts",
                   "the contact columns disagree on the number of contacts");
    }
    for (const auto& [position, transform] : {std::pair{1, 9}, std::pair{3, 10}}) {
      const Pose pose = pose_from_rows(*values[static_cast<std::size_t>(transform)]);
      if (brace(pose_position(pose), space_complete_code) != q.text(position + 1)) {
        problems.add("row", "grasp", id, grasp_value_column_names[static_cast<std::size_t>(position)],
                     std::string("disagrees with ") +
                         grasp_value_column_names[static_cast<std::size_t>(transform)] +
                         " (one of them was changed after the grasp was stored)");
      }
    }
  }
}

inline void check_model_rows(SqliteConnection& c, ProblemList& problems) {
  std::map<std::int64_t, std::vector<std::string>> tag_rows;
  {
    CheckQuery q(c, "SELECT original_model_id, original_model_tag FROM original_model_tag "
                    "ORDER BY original_model_id, original_model_tag_rank");
    while (q.step()) tag_rows[q.integer(0)].push_back(q.text(1));
  }
  CheckQuery q(c, "SELECT original_model_id, original_model_tags, original_model_grasping_rescale, "
                  "original_model_approximate_radius, original_model_center_of_mass, "
                  "original_model_principal_axes, original_model_descriptor FROM original_model "
                  "ORDER BY original_model_id");
  while (q.step()) {
    const std::int64_t id = q.integer(0);
    const auto tags = parse_tags(q.text(1));
    if (!tags) {
      problems.add("row", "original_model", id, "original_model_tags", "malformed array " + quoted_excerpt(q.text(1)));
    } else if (*tags != tag_rows[id]) {
      problems.add("row", "original_model_tag", id, "original_model_tag",
                   "the tag rows are not the model's tags " + quoted_excerpt(q.text(1)));
    }
    for (int column : {2, 3}) {
      if (!std::isfinite(q.real(column)) || (q.type(column) != SQLITE_FLOAT && q.type(column) != SQLITE_INTEGER)) {
        problems.add("row", "original_model", id, column == 2 ? "original_model_grasping_rescale"
                                                              : "original_model_approximate_radius",
                     "not a finite number: " + quoted_excerpt(q.text(column)));
      }
    }
    const std::tuple<int, const char*, std::size_t> arrays[] = {
        {4, "original_model_center_of_mass", 3}, {5, "original_model_principal_axes", 9},
        {6, "original_model_descriptor", 0}};
    for (const auto& [column, name, size] : arrays) {
      const auto v = parse_brace(q.text(column));
      if (!v || (size != 0 && v->size() != size)) {
        problems.add("row", "original_model", id, name, "malformed array " + quoted_excerpt(q.text(column)));
      }
    }
  }
  CheckQuery a(c, "SELECT alignment_id, alignment FROM alignment ORDER BY alignment_id");
  while (a.step()) {
    const auto v = parse_brace(a.text(1));
    if (!v || v->size() != 12) {
      problems.add("row", "alignment", a.integer(0), "alignment", "malformed array " + quoted_excerpt(a.text(1)));
    }
  }
}

/// Each recorded hand digest is 16 lowercase hex digits with a positive DOF count, the DOF
/// count of the hand's first stored grasp.
inline void check_hand_digest_rows(SqliteConnection& c, ProblemList& problems) {
  CheckQuery q(c, "SELECT d.hand_id, d.hand_digest, d.hand_digest_dofs, (SELECT g.grasp_pregrasp_joints "
                  "FROM grasp g WHERE g.hand_id = d.hand_id ORDER BY g.grasp_id LIMIT 1), (SELECT "
                  "min(g.grasp_id) FROM grasp g WHERE g.hand_id = d.hand_id) FROM hand_digest d "
                  "ORDER BY d.hand_id");
  while (q.step()) {
    const std::int64_t id = q.integer(0);
    const std::string digest = q.text(1);
    if (digest.size() != 16 || digest.find_first_not_of("0123456789abcdef") != std::string::npos) {
      problems.add("row", "hand_digest", id, "hand_digest", "not 16 lowercase hex digits: " + quoted_excerpt(digest));
    }
    const std::int64_t dofs = q.integer(2);
    if (dofs < 1) {
      problems.add("row", "hand_digest", id, "hand_digest_dofs", "not a positive DOF count: " + quoted_excerpt(q.text(2)));
      continue;
    }
    if (q.type(3) == SQLITE_NULL) continue;
    const auto joints = parse_brace(q.text(3), pose_dof_code);
    if (joints && static_cast<std::int64_t>(joints->size()) != dofs) {
      problems.add("row", "hand_digest", id, "hand_digest_dofs",
                   "records " + std::to_string(dofs) + " DOFs, but grasp " + std::to_string(q.integer(4)) +
                       " of the hand has " + std::to_string(joints->size()));
    }
  }
}

inline void check_jobs(const SqliteStore& store, SqliteConnection& c, StoreCheck& out,
                       ProblemList& problems) {
  const std::optional<std::string> seed_text = store.meta("build.seed");
  const std::optional<std::uint64_t> seed = seed_text ? parse_uint64(*seed_text) : std::nullopt;
  CheckQuery q(c, "SELECT j.build_job_id, j.build_job_status, j.build_job_grasps, j.build_job_seed, "
                  "m.original_model_name, s.scaled_model_scale, h.hand_name, (SELECT count(*) FROM "
                  "grasp g WHERE g.scaled_model_id = j.scaled_model_id AND g.hand_id = j.hand_id), "
                  "(SELECT min(grasp_id) FROM grasp g WHERE g.scaled_model_id = j.scaled_model_id AND "
                  "g.hand_id = j.hand_id), (SELECT max(grasp_id) FROM grasp g WHERE g.scaled_model_id "
                  "= j.scaled_model_id AND g.hand_id = j.hand_id) FROM build_job j JOIN scaled_model s "
                  "ON s.scaled_model_id = j.scaled_model_id JOIN original_model m ON "
                  "m.original_model_id = s.original_model_id JOIN hand h ON h.hand_id = j.hand_id "
                  "ORDER BY j.build_job_id");
  while (q.step()) {
    ++out.jobs;
    const std::int64_t id = q.integer(0);
    const std::string status = q.text(1);
    const std::int64_t counted = q.integer(2);
    const std::int64_t stored = q.integer(7);
    const std::string job = " (" + q.text(4) + " at " + scale_text(q.real(5)) + ", " + q.text(6) + ")";
    const std::string rows = stored == 0 ? std::string("none")
                                         : "grasp rows " + std::to_string(q.integer(8)) + " to " +
                                               std::to_string(q.integer(9));
    if (seed && static_cast<std::uint64_t>(q.integer(3)) != job_seed(*seed, q.text(4), q.real(5), q.text(6))) {
      problems.add("job", "build_job", id, "build_job_seed",
                   "not the seed build.seed " + *seed_text + " gives this job" + job);
    }
    if (status == "pending") {
      if (stored != 0) {
        problems.add("job", "build_job", id, "build_job_status",
                     "pending, yet " + std::to_string(stored) + " grasp(s) of its scaled model and hand are stored" +
                         job + "; " + rows);
      }
      continue;
    }
    if (stored != counted) {
      problems.add("job", "build_job", id, "build_job_grasps",
                   "counts " + std::to_string(counted) + " grasp(s), " + std::to_string(stored) +
                       " are stored" + job + "; " + rows);
    }
    if (out.schema_version < 2) continue;
    const std::optional<std::string> digest = store.stored_job_digest(id);
    if (!digest) {
      problems.add("digest", "build_job", id, "build_job_digest", "done without a content digest" + job);
      continue;
    }
    ++out.digests_checked;
    const std::string now = store.computed_job_digest(id);
    if (now != *digest) {
      problems.add("digest", "build_job", id, "build_job_digest",
                   "its grasps changed since they were stored" + job + ": " + rows + ", digest " +
                       *digest + " then, " + now + " now");
    }
  }
}

}  // namespace detail

/// Checks `store` (see the file comment), reporting at most `max_problems` problems. Throws
/// only when the store cannot be read at all.
inline StoreCheck check_store(const SqliteStore& store, std::size_t max_problems = 1000) {
  StoreCheck out;
  detail::ProblemList problems(out, max_problems);
  detail::SqliteConnection& c = store.connection();
  out.schema_version = store.file_schema_version();
  if (out.schema_version < SqliteStore::schema_version) {
    out.notes.push_back("schema version " + std::to_string(out.schema_version) +
                        (out.schema_version < 2 ? ": no job digests, no hand digests" : ": no hand digests") +
                        "; a writing command (graspdb build) migrates it to version " +
                        std::to_string(SqliteStore::schema_version));
  }
  const auto guarded = [&](const char* check, auto&& body) {
    try {
      body();
    } catch (const Error& e) {
      problems.add(check, "", 0, "", "cannot finish: " + e.reason());
    }
  };
  guarded("integrity", [&] {
    for (const std::string& line : store.damage(true)) problems.add("integrity", "", 0, "", line);
  });
  guarded("foreign_key", [&] {
    detail::CheckQuery q(c, "PRAGMA foreign_key_check");
    while (q.step()) {
      problems.add("foreign_key", q.text(0), q.integer(1), "",
                   "refers to a missing row of table " + q.text(2));
    }
  });
  guarded("schema", [&] { detail::check_schema(c, out.schema_version, problems); });
  guarded("row", [&] {
    detail::check_grasp_rows(c, out, problems);
    detail::check_model_rows(c, problems);
    if (out.schema_version >= 3) detail::check_hand_digest_rows(c, problems);
  });
  guarded("job", [&] { detail::check_jobs(store, c, out, problems); });
  return out;
}

}  // namespace graspdb
