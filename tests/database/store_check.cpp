// Specification of `check_store`: a sound store passes every check with every job's digest
// compared; each kind of damage is found and named by table, row and column: a changed digit
// in a stored pose (its row and its job), in a quality (its job), a lost grasp, a foreign
// object in the schema, and pages SQLite itself finds malformed.

#include "graspdb/database/store_check.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "graspdb/database/store_grasp_source.hpp"
#include "store_support.hpp"

namespace graspdb {
namespace {

using test::TempDir;

std::filesystem::path checked_store(const TempDir& dir, const std::string& name) {
  const auto file = dir / name;
  SqliteStore store = SqliteStore::open(file, OpenMode::create);
  test::fill_store(store, 3, 4, 31);
  return file;
}

bool names(const StoreCheck& c, const std::string& check, const std::string& table,
           std::int64_t row, const std::string& column) {
  for (const StoreProblem& p : c.problems) {
    if (p.check == check && p.table == table && p.row == row && p.column == column) return true;
  }
  return false;
}

std::string listed(const StoreCheck& c) {
  std::string out;
  for (const StoreProblem& p : c.problems) {
    out += p.check + " " + p.table + " " + std::to_string(p.row) + " " + p.column + ": " + p.message + "\n";
  }
  return out;
}

TEST(StoreCheck, ASoundStorePassesWithEveryDigestCompared) {
  TempDir dir("check");
  const auto file = checked_store(dir, "sound.sqlite");
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  const StoreCheck c = check_store(store);
  EXPECT_TRUE(c.sound()) << listed(c);
  EXPECT_EQ(c.schema_version, SqliteStore::schema_version);
  EXPECT_EQ(c.grasps, 3 * 2 * 2 * 4);
  EXPECT_EQ(c.jobs, 12);
  EXPECT_EQ(c.digests_checked, 12);
  EXPECT_TRUE(c.notes.empty());
}

TEST(StoreCheck, AChangedDigitInAStoredPoseNamesItsRowAndItsJob) {
  TempDir dir("check");
  const auto file = checked_store(dir, "pose.sqlite");
  std::int64_t grasp = 0, job = 0;
  {
    const auto store = SqliteStore::open(file, OpenMode::read_only);
    const BuildJobRecord j = store.jobs().at(4);
    job = j.id;
    grasp = store.grasps(j.scaled_model_id, j.hand_id).at(2).id;
  }
  // The sign of the grasp pose matrix's first entry, r00.
  ASSERT_EQ(test::execute_sql(file, "UPDATE grasp SET grasp_grasp_transform = '{' || CASE "
                                    "substr(grasp_grasp_transform, 2, 1) WHEN '-' THEN substr(grasp_grasp_transform, 3) "
                                    "ELSE '-' || substr(grasp_grasp_transform, 2) END WHERE grasp_id = " + std::to_string(grasp)),
            "");
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  const StoreCheck c = check_store(store);
  EXPECT_TRUE(names(c, "row", "grasp", grasp, "grasp_grasp_position")) << listed(c);
  EXPECT_TRUE(names(c, "digest", "build_job", job, "build_job_digest")) << listed(c);
  EXPECT_EQ(c.problems.size(), 2u) << listed(c);
}

TEST(StoreCheck, AChangedQualityNamesItsJob) {
  TempDir dir("check");
  const auto file = checked_store(dir, "quality.sqlite");
  ASSERT_EQ(test::execute_sql(file, "UPDATE grasp SET grasp_epsilon_quality = grasp_epsilon_quality + 0.001 "
                                    "WHERE grasp_id = 7"),
            "");
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  std::int64_t job = 0;
  for (const BuildJobRecord& j : store.jobs()) {
    for (const GraspRecord& g : store.grasps(j.scaled_model_id, j.hand_id)) {
      if (g.id == 7) job = j.id;
    }
  }
  const StoreCheck c = check_store(store);
  EXPECT_TRUE(names(c, "digest", "build_job", job, "build_job_digest")) << listed(c);
  EXPECT_EQ(c.problems.size(), 1u) << listed(c);
}

TEST(StoreCheck, ALostGraspAndAForeignTableAreNamed) {
  TempDir dir("check");
  const auto file = checked_store(dir, "lost.sqlite");
  ASSERT_EQ(test::execute_sql(file, "DELETE FROM grasp WHERE grasp_id = 1; CREATE TABLE notes (x TEXT);"), "");
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  const StoreCheck c = check_store(store);
  const BuildJobRecord first = store.jobs().at(0);
  EXPECT_TRUE(names(c, "job", "build_job", first.id, "build_job_grasps")) << listed(c);
  EXPECT_TRUE(names(c, "digest", "build_job", first.id, "build_job_digest")) << listed(c);
  bool foreign = false;
  for (const StoreProblem& p : c.problems) foreign |= p.check == "schema" && p.message == "table 'notes' is not graspdb's";
  EXPECT_TRUE(foreign) << listed(c);
}

TEST(StoreCheck, PagesSqliteFindsMalformedAreIntegrityProblems) {
  TempDir dir("check");
  const auto file = checked_store(dir, "pages.sqlite");
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_GE(bytes.size(), 4u * 4096);
  // Scribble over the middle of the last page (a b-tree page of the data, not the schema).
  const std::size_t page = bytes.size() - 4096;
  for (std::size_t i = page + 8; i < page + 4000; ++i) bytes[i] = static_cast<char>(0x5A ^ (i * 7));
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  EXPECT_FALSE(store.damage().empty());
  const StoreCheck c = check_store(store);
  ASSERT_FALSE(c.sound());
  EXPECT_EQ(c.problems.front().check, "integrity") << listed(c);
}

TEST(StoreCheck, TheGraspSourceRefusesTheGraspsOfAChangedJob) {
  TempDir dir("check");
  const auto file = checked_store(dir, "source.sqlite");
  BuildJobRecord job;
  {
    const auto store = SqliteStore::open(file, OpenMode::read_only);
    job = store.jobs().at(1);
    const StoreGraspSource source(store);
    EXPECT_EQ(source.grasps(job.scaled_model_id, "human").size() +
                  source.grasps(job.scaled_model_id, "barrett-rubber").size(),
              8u);
  }
  ASSERT_EQ(test::execute_sql(file, "UPDATE grasp SET grasp_volume_quality = 0.5 WHERE grasp_id = "
                                    "(SELECT min(g.grasp_id) FROM grasp g JOIN build_job j ON "
                                    "j.scaled_model_id = g.scaled_model_id AND j.hand_id = g.hand_id "
                                    "WHERE j.build_job_id = " + std::to_string(job.id) + ")"),
            "");
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  const StoreGraspSource source(store);
  const std::string hand = *store.hand_name(job.hand_id);
  try {
    source.grasps(job.scaled_model_id, hand);
    ADD_FAILURE() << "changed grasps were read";
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "build job " + std::to_string(job.id));
    EXPECT_NE(e.reason().find("its grasps changed since they were stored"), std::string::npos) << e.what();
  }
  // The other jobs read as before.
  const BuildJobRecord other = store.jobs().at(0);
  EXPECT_EQ(source.grasps(other.scaled_model_id, *store.hand_name(other.hand_id)).size(), 4u);
}

TEST(StoreCheck, AVersionOneStoreChecksWithANoteAndNoDigests) {
  TempDir dir("check");
  const auto file = checked_store(dir, "v1.sqlite");
  test::make_version_one(file);
  const auto store = SqliteStore::open(file, OpenMode::read_only);
  const StoreCheck c = check_store(store);
  EXPECT_TRUE(c.sound()) << listed(c);
  EXPECT_EQ(c.schema_version, 1);
  EXPECT_EQ(c.digests_checked, 0);
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("no job digests, no hand digests"), std::string::npos) << c.notes[0];
  EXPECT_NE(c.notes[0].find("migrates it to version " + std::to_string(SqliteStore::schema_version)),
            std::string::npos)
      << c.notes[0];
}

}  // namespace
}  // namespace graspdb
