// Specification of the store's schema version 2: each done job keeps the digest of its
// grasps as stored (FNV-1a over the stored column texts, checked against a byte-by-byte
// recomputation), the schema itself refuses a second copy of a job's grasps whoever writes
// the file, a version-1 store reads as it is and is migrated in place when opened for
// writing, and two processes creating one file at once make one store.

#include <gtest/gtest.h>

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "graspdb/database/job_digest.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "store_support.hpp"

namespace graspdb {
namespace {

using test::TempDir;

std::string file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The digest of job `job_id` recomputed the slow, obvious way: the stored texts read through
/// the plain C API, concatenated as the definition says, hashed byte by byte.
std::string digest_by_hand(const std::filesystem::path& file, std::int64_t job_id) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.string().c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  const std::string sql =
      "SELECT g.grasp_pregrasp_joints, g.grasp_pregrasp_position, g.grasp_grasp_joints, "
      "g.grasp_grasp_position, g.grasp_contacts, g.grasp_epsilon_quality, g.grasp_volume_quality, "
      "g.grasp_energy, g.grasp_pregrasp_eigen, g.grasp_pregrasp_transform, g.grasp_grasp_transform, "
      "g.grasp_grasp_joint_angles, g.grasp_contact_normals, g.grasp_contact_mu, "
      "g.grasp_contact_links, g.grasp_contact_frames FROM grasp g JOIN build_job j ON "
      "j.scaled_model_id = g.scaled_model_id AND j.hand_id = g.hand_id WHERE j.build_job_id = " +
      std::to_string(job_id) + " ORDER BY g.grasp_id";
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK);
  std::string bytes;
  int grasps = 0;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    for (int i = 0; i < 16; ++i) {
      if (i >= 5 && i <= 7) {
        char text[32];
        const double v = sqlite3_column_double(stmt, i);
        const auto r = std::to_chars(text, text + sizeof text, v == 0.0 ? 0.0 : v);
        bytes.append(text, r.ptr);
      } else {
        bytes += reinterpret_cast<const char*>(sqlite3_column_text(stmt, i));
      }
      bytes += '\t';
    }
    bytes += '\n';
    ++grasps;
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return std::to_string(grasps) + ":" + hex;
}

/// One model at one scale, one hand and a source; returns (scaled model, hand, source).
struct Key {
  std::int64_t scaled, hand, source;
};
Key one_key(SqliteStore& store, std::uint64_t& state) {
  const auto model = store.insert_original_model(test::random_model(state, "m", {"mug"}));
  const auto scaled = store.insert_scaled_model({0, model, "m_1", 1.0, 0.05});
  return {scaled, store.ensure_hand("human"), store.ensure_grasp_source("EIGENGRASPS", "")};
}

std::vector<GraspRecord> some_grasps(std::uint64_t& state, const Key& k, int n) {
  std::vector<GraspRecord> out;
  for (int i = 0; i < n; ++i) out.push_back({0, k.scaled, k.hand, k.source, test::random_grasp(state, "human", i % 4)});
  return out;
}

TEST(StoreSchema, TheDigestOfNoGraspsIsTheFnvOffsetBasis) {
  EXPECT_EQ(job_digest(std::span<const Grasp>()), "0:cbf29ce484222325");
}

TEST(StoreSchema, CompleteJobStoresTheDigestOfItsGraspsAsStored) {
  TempDir dir("schema");
  const auto file = dir / "db.sqlite";
  std::vector<std::int64_t> jobs;
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    test::fill_store(store, 3, 5, 21);
    for (const BuildJobRecord& j : store.jobs()) {
      ASSERT_EQ(j.status, JobStatus::done);
      const auto stored = store.stored_job_digest(j.id);
      ASSERT_TRUE(stored.has_value());
      EXPECT_EQ(*stored, store.computed_job_digest(j.id));
      std::vector<Grasp> read;
      for (const GraspRecord& g : store.grasps(j.scaled_model_id, j.hand_id)) read.push_back(g.grasp);
      EXPECT_EQ(*stored, job_digest(read)) << "the grasps read back digest as they were written";
      EXPECT_EQ(stored->substr(0, 2), "5:");
      jobs.push_back(j.id);
    }
  }
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  for (const std::int64_t job : jobs) EXPECT_EQ(store.stored_job_digest(job), digest_by_hand(file, job));
}

TEST(StoreSchema, AChangedDigitInAStoredGraspChangesItsJobsDigestOnly) {
  TempDir dir("schema");
  const auto file = dir / "db.sqlite";
  std::int64_t grasp = 0;
  std::vector<BuildJobRecord> jobs;
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    test::fill_store(store, 2, 3, 22);
    jobs = store.jobs();
    grasp = store.grasps(jobs[1].scaled_model_id, jobs[1].hand_id).at(1).id;
  }
  // The last digit of the pre-grasp's x position in the CGDB column, which no read uses.
  ASSERT_EQ(test::execute_sql(file,
                              "UPDATE grasp SET grasp_pregrasp_position = substr(grasp_pregrasp_position, 1, "
                              "instr(grasp_pregrasp_position, ',') + 2) || CASE substr(grasp_pregrasp_position, "
                              "instr(grasp_pregrasp_position, ',') + 3, 1) WHEN '7' THEN '8' ELSE '7' END || "
                              "substr(grasp_pregrasp_position, instr(grasp_pregrasp_position, ',') + 4) "
                              "WHERE grasp_id = " + std::to_string(grasp)),
            "");
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  for (const BuildJobRecord& j : jobs) {
    const bool changed = store.computed_job_digest(j.id) != store.stored_job_digest(j.id);
    EXPECT_EQ(changed, j.id == jobs[1].id) << "job " << j.id;
  }
}

TEST(StoreSchema, AGraspOfAPendingJobIsRefused) {
  TempDir dir("schema");
  std::uint64_t state = 23;
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  const Key k = one_key(store, state);
  store.insert_job({0, k.scaled, k.hand, JobStatus::pending, 1, 0, 0, 0});
  try {
    store.insert_grasp(some_grasps(state, k, 1)[0]);
    ADD_FAILURE() << "a grasp of a pending job was stored";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("grasp of a pending build job"), std::string::npos) << e.what();
  }
  EXPECT_EQ(store.counts().grasps, 0);
}

TEST(StoreSchema, ADoneJobTakesNoGraspBeyondItsCount) {
  TempDir dir("schema");
  std::uint64_t state = 24;
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  const Key k = one_key(store, state);
  const auto job = store.insert_job({0, k.scaled, k.hand, JobStatus::pending, 1, 0, 0, 0});
  const auto grasps = some_grasps(state, k, 3);
  store.complete_job(job, 1.0, 10, grasps);
  EXPECT_THROW(store.insert_grasp(grasps[0]), Error);
  EXPECT_EQ(store.counts().grasps, 3);
  // The order of an importer or a merge: a done job first, then its grasps up to its count.
  std::uint64_t other = 25;
  SqliteStore copy = SqliteStore::open(dir / "copy.sqlite", OpenMode::create);
  const Key c = one_key(copy, other);
  copy.insert_job({0, c.scaled, c.hand, JobStatus::done, 1, 2.0, 2, 7});
  const auto more = some_grasps(other, c, 3);
  copy.insert_grasp(more[0]);
  copy.insert_grasp(more[1]);
  EXPECT_THROW(copy.insert_grasp(more[2]), Error);
  EXPECT_EQ(copy.counts().grasps, 2);
}

TEST(StoreSchema, AnyWriterIsHeldToTheJobRules) {
  TempDir dir("schema");
  const auto file = dir / "db.sqlite";
  std::uint64_t state = 26;
  Key k{};
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    k = one_key(store, state);
    store.insert_scaled_model({0, store.scaled_models().at(0).original_model_id, "m_2", 2.0, 0.1});
    // Grasps of a key without a job (a CGDB's own grasps) are free.
    for (const GraspRecord& g : some_grasps(state, k, 2)) store.insert_grasp(g);
  }
  const std::string key = std::to_string(k.scaled) + ", " + std::to_string(k.hand);
  // A pending job over grasps, or a done one counting fewer: refused by plain SQL too.
  EXPECT_NE(test::execute_sql(file, "INSERT INTO build_job (scaled_model_id, hand_id, build_job_status, "
                                    "build_job_seed, build_job_seconds, build_job_grasps, build_job_evaluations) "
                                    "VALUES (" + key + ", 'pending', 1, 0, 0, 0)"),
            "");
  EXPECT_NE(test::execute_sql(file, "INSERT INTO build_job (scaled_model_id, hand_id, build_job_status, "
                                    "build_job_seed, build_job_seconds, build_job_grasps, build_job_evaluations) "
                                    "VALUES (" + key + ", 'done', 1, 0, 1, 0)"),
            "");
  ASSERT_EQ(test::execute_sql(file, "INSERT INTO build_job (scaled_model_id, hand_id, build_job_status, "
                                    "build_job_seed, build_job_seconds, build_job_grasps, build_job_evaluations) "
                                    "VALUES (" + key + ", 'done', 1, 0, 2, 0)"),
            "");
  // Back to pending, a smaller count, or a moved grasp: refused.
  EXPECT_NE(test::execute_sql(file, "UPDATE build_job SET build_job_status = 'pending'"), "");
  EXPECT_NE(test::execute_sql(file, "UPDATE build_job SET build_job_grasps = 1"), "");
  EXPECT_NE(test::execute_sql(file, "UPDATE grasp SET scaled_model_id = (SELECT max(scaled_model_id) "
                                    "FROM scaled_model)"),
            "");
  // Emptied, the job may be pending again; then no grasp enters before its done mark.
  ASSERT_EQ(test::execute_sql(file, "DELETE FROM grasp; UPDATE build_job SET build_job_status = 'pending', "
                                    "build_job_grasps = 0"),
            "");
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  EXPECT_EQ(store.counts().grasps, 0);
  EXPECT_EQ(store.counts().jobs_pending, 1);
}

TEST(StoreSchema, AVersionOneStoreReadsAsItIsAndMigratesWhenOpenedForWriting) {
  TempDir dir("schema");
  const auto file = dir / "v1.sqlite";
  std::vector<BuildJobRecord> jobs;
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    test::fill_store(store, 2, 4, 27);
    jobs = store.jobs();
  }
  test::make_version_one(file);
  const std::string bytes = file_bytes(file);
  std::vector<GraspRecord> grasps;
  {
    const auto store = SqliteStore::open(file, OpenMode::read_only);
    EXPECT_EQ(store.file_schema_version(), 1);
    EXPECT_EQ(store.jobs(), jobs);
    EXPECT_FALSE(store.stored_job_digest(jobs[0].id).has_value());
    grasps = store.all_grasps();
    EXPECT_EQ(grasps.size(), 2u * 2 * 2 * 4);
  }
  EXPECT_EQ(file_bytes(file), bytes) << "a read-only open changed a version-1 store";
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::read_write);
    EXPECT_EQ(store.file_schema_version(), SqliteStore::schema_version);
    EXPECT_EQ(store.meta("schema_version"), std::to_string(SqliteStore::schema_version));
    EXPECT_EQ(store.jobs(), jobs);
    EXPECT_TRUE(store.all_grasps() == grasps);
    for (const BuildJobRecord& j : jobs) {
      EXPECT_EQ(store.stored_job_digest(j.id), digest_by_hand(file, j.id));
    }
    // The rules hold from now on.
    EXPECT_THROW(store.insert_grasp(grasps[0]), Error);
  }
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  EXPECT_EQ(store.file_schema_version(), SqliteStore::schema_version);
}

TEST(StoreSchema, ProcessesCreatingOneFileAtOnceMakeOneStore) {
  TempDir dir("schema");
  const auto file = dir / "shared.sqlite";
  constexpr int processes = 4;
  std::vector<pid_t> children;
  for (int i = 0; i < processes; ++i) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int status = 0;
      try {
        SqliteStore store = SqliteStore::open(file, OpenMode::create);
        store.ensure_hand(test::numbered("hand", i));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "process %d: %s\n", i, e.what());
        status = 1;
      }
      _exit(status);
    }
    children.push_back(pid);
  }
  for (const pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  EXPECT_EQ(store.hands().size(), static_cast<std::size_t>(processes));
}

}  // namespace
}  // namespace graspdb
