#pragma once
// Fixtures for the store tests: random records with every field set (awkward doubles
// included: tiny, huge, negative zero, subnormal), a small filled store, and SQL run on a
// plain SQLite connection, as any other writer would (to tamper with a file, or to turn a
// store into a version-1 store).

#include <gtest/gtest.h>

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "support/temp_dir.hpp"

namespace graspdb::test {

/// `prefix` followed by the decimal `i` (GCC 12 warns falsely on `"m" + std::to_string(i)`).
inline std::string numbered(const char* prefix, long long i) {
  std::string s = prefix;
  s += std::to_string(i);
  return s;
}

/// A uniform double in [lo, hi) from raw 64-bit draws (deterministic across libraries).
inline double uniform(std::uint64_t& state, double lo, double hi) {
  state += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
}

/// A double of any magnitude now and then, else an ordinary one in [lo, hi).
inline double awkward(std::uint64_t& state, double lo, double hi) {
  const double pick = uniform(state, 0.0, 1.0);
  if (pick < 0.03) return -0.0;
  if (pick < 0.06) return std::numeric_limits<double>::denorm_min() * 7.0;
  if (pick < 0.09) return std::ldexp(uniform(state, -1.0, 1.0), static_cast<int>(uniform(state, -300, 300)));
  return uniform(state, lo, hi);
}

inline Pose random_pose(std::uint64_t& state) {
  Quat q(uniform(state, -1, 1), uniform(state, -1, 1), uniform(state, -1, 1), uniform(state, -1, 1));
  q.normalize();
  Pose p = Pose::Identity();
  p.linear() = q.toRotationMatrix();
  p.translation() = Vec3(awkward(state, -0.2, 0.2), uniform(state, -0.2, 0.2), uniform(state, -0.2, 0.2));
  return p;
}

inline std::vector<double> random_values(std::uint64_t& state, std::size_t n, double lo, double hi) {
  std::vector<double> v(n);
  for (double& x : v) x = awkward(state, lo, hi);
  return v;
}

/// A grasp with every field set, `contacts` contacts, hand `hand`.
inline Grasp random_grasp(std::uint64_t& state, const std::string& hand, int contacts = 4) {
  Grasp g;
  g.hand = hand;
  g.pregrasp_pose = random_pose(state);
  g.pregrasp_dofs = random_values(state, 4, -1.0, 2.5);
  g.pregrasp_eigen = random_values(state, 2, -1.0, 1.0);
  g.grasp_pose = random_pose(state);
  g.grasp_dofs = random_values(state, 4, -1.0, 2.5);
  g.grasp_joints = random_values(state, 7, -1.0, 2.5);
  for (int i = 0; i < contacts; ++i) {
    Contact c = make_contact(Vec3(awkward(state, -0.1, 0.1), uniform(state, -0.1, 0.1),
                                  uniform(state, -0.1, 0.1)),
                             Vec3(uniform(state, -1, 1), uniform(state, -1, 1), uniform(state, -1, 1)),
                             uniform(state, 0.2, 1.0), static_cast<int>(uniform(state, -1, 12)));
    g.contacts.push_back(c);
  }
  g.epsilon = awkward(state, 0.0, 0.5);
  g.volume = uniform(state, 0.0, 0.1);
  g.energy = uniform(state, -100.0, 10.0);
  return g;
}

inline OriginalModelRecord random_model(std::uint64_t& state, const std::string& name,
                                        Label label) {
  OriginalModelRecord m;
  m.name = name;
  m.geometry_path = "db/0/" + name + "/" + name + ".off";
  m.label = std::move(label);
  m.rescale = std::abs(awkward(state, 0.001, 2.0)) + std::numeric_limits<double>::denorm_min();   // > 0
  m.approximate_radius = uniform(state, 0.03, 0.08);
  m.center_of_mass = Vec3(awkward(state, -0.1, 0.1), uniform(state, -0.1, 0.1), uniform(state, -0.1, 0.1));
  m.principal_axes = random_pose(state).linear();
  m.descriptor = random_values(state, 121, 0.0, 1.0);
  return m;
}


/// Fills `store` with `models` models (labels of 2 classes each), 2 scales each, 2 hands, a source,
/// `grasps_per_job` grasps per (scaled model, hand) committed as done jobs, neighbours,
/// alignments and meta values. Deterministic in `seed`.
inline void fill_store(SqliteStore& store, int models, int grasps_per_job, std::uint64_t seed) {
  std::uint64_t state = seed;
  const std::int64_t source = store.ensure_grasp_source("EIGENGRASPS", "eigengrasp planner");
  const std::int64_t hand_a = store.ensure_hand("barrett-rubber");
  const std::int64_t hand_b = store.ensure_hand("human");
  const std::int64_t zernike = store.ensure_distance_function("ZERNIKE", "L2 over descriptors");
  const std::int64_t pca = store.ensure_alignment_method("PCA");
  std::vector<std::int64_t> ids;
  for (int m = 0; m < models; ++m) {
    const std::string name = numbered("m", 100 + m);
    const std::int64_t id = store.insert_original_model(
        random_model(state, name, {m % 2 ? "mug" : "bottle", "household"}));
    ids.push_back(id);
    for (double scale : {0.75, 1.25}) {
      ScaledModelRecord s;
      s.original_model_id = id;
      s.name = numbered("graspdb_", scale) + "_" + name;
      s.scale = scale;
      s.approximate_radius = scale * uniform(state, 0.03, 0.08);
      const std::int64_t sid = store.insert_scaled_model(s);
      for (std::int64_t hand : {hand_a, hand_b}) {
        BuildJobRecord job;
        job.scaled_model_id = sid;
        job.hand_id = hand;
        job.seed = static_cast<std::uint64_t>(uniform(state, 0, 1) * 1.8e19);
        const std::int64_t jid = store.insert_job(job);
        std::vector<GraspRecord> grasps;
        for (int g = 0; g < grasps_per_job; ++g) {
          GraspRecord r;
          r.grasp_source_id = source;
          r.grasp = random_grasp(state, hand == hand_a ? "barrett-rubber" : "human", 1 + g % 5);
          grasps.push_back(r);
        }
        store.complete_job(jid, uniform(state, 0.5, 30.0), static_cast<std::int64_t>(uniform(state, 1, 1e6)), grasps);
      }
    }
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::vector<NeighbourRecord> ns;
    for (std::size_t j = 0; j < ids.size(); ++j) {
      if (i == j) continue;
      NeighbourRecord n;
      n.neighbour_original_model_id = ids[j];
      n.distance = uniform(state, 0.0, 3.0);
      ns.push_back(n);
    }
    store.replace_neighbours(ids[i], zernike, ns);
    if (i + 1 < ids.size()) {
      AlignmentRecord a;
      a.original_model_id = ids[i];
      a.alignment_original_model_id = ids[i + 1];
      a.alignment_method_id = pca;
      a.alignment = random_pose(state);
      store.insert_alignment(a);
    }
  }
  store.set_meta("model_root", "/models");
  store.set_meta("seed", "7");
}

/// Runs `sql` on a plain SQLite connection to `file` (no graspdb code involved); returns
/// SQLite's error message, empty on success.
inline std::string execute_sql(const std::filesystem::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  if (sqlite3_open(file.string().c_str(), &db) != SQLITE_OK) {
    const std::string message = sqlite3_errmsg(db);
    sqlite3_close(db);
    return message.empty() ? "cannot open" : message;
  }
  char* error = nullptr;
  std::string message;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    message = error ? error : "failed";
  }
  sqlite3_free(error);
  sqlite3_close(db);
  return message;
}

/// Turns the (closed) current store `file` into the version-2 store an older graspdb wrote:
/// no hand digests.
inline void make_version_two(const std::filesystem::path& file) {
  ASSERT_EQ(execute_sql(file, "BEGIN; DROP TABLE hand_digest; PRAGMA user_version = 2; "
                              "UPDATE graspdb_meta SET graspdb_meta_value = '2' WHERE "
                              "graspdb_meta_key = 'schema_version'; COMMIT;"),
            "");
}

/// Turns the (closed) current store `file` into the version-1 store an older graspdb wrote:
/// no hand digests, no job digests, no triggers.
inline void make_version_one(const std::filesystem::path& file) {
  std::string sql = "BEGIN; DROP TABLE hand_digest;";
  for (std::string_view trigger : detail::store_trigger_names) {
    sql += "DROP TRIGGER " + std::string(trigger) + ";";
  }
  sql += "ALTER TABLE build_job DROP COLUMN build_job_digest; PRAGMA user_version = 1; "
         "UPDATE graspdb_meta SET graspdb_meta_value = '1' WHERE graspdb_meta_key = "
         "'schema_version'; COMMIT;";
  ASSERT_EQ(execute_sql(file, sql), "");
}

}  // namespace graspdb::test
