// Specification of the builder against files it did not write and builds it does not run
// alone: a pending job that already has grasps (the resumed build would store them twice) is
// refused, naming the job, with nothing stored; a store another build holds is refused at
// once, naming the holder, with nothing written; a lock file left by a killed build does not
// block, and a finished build leaves none.

#include "graspdb/database/builder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "builder_support.hpp"
#include "graspdb/database/detail/build_lock.hpp"
#include "graspdb/database/store_check.hpp"
#include "store_support.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

using namespace graspdb::test;

class BuilderFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>("faults");
    write_models(dir_->path() / "models", {2, 19});
    auto store = SqliteStore::open(built(), OpenMode::create);
    QuietObserver quiet;
    build_database(fast_options(models()), store, quiet);
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static fs::path models() { return dir_->path() / "models"; }
  static fs::path built() { return dir_->path() / "built.sqlite"; }
  /// A copy of the built database, named `name`.
  static fs::path copy_of_built(const std::string& name) {
    const fs::path copy = dir_->path() / name;
    fs::copy_file(built(), copy, fs::copy_options::overwrite_existing);
    return copy;
  }
  static std::unique_ptr<TempDir> dir_;
};
std::unique_ptr<TempDir> BuilderFaults::dir_;

TEST_F(BuilderFaults, APendingJobWithGraspsIsRefusedNamingItAndNothingIsStoredTwice) {
  const fs::path db = copy_of_built("pending_with_grasps.sqlite");
  std::int64_t total = 0, of_job = 0;
  {
    const auto store = SqliteStore::open(db, OpenMode::read_only);
    total = store.counts().grasps;
    const BuildJobRecord job = store.jobs().at(2);
    ASSERT_EQ(job.id, 3);
    of_job = static_cast<std::int64_t>(store.grasps(job.scaled_model_id, job.hand_id).size());
    ASSERT_GT(of_job, 0);
  }
  // What a version-1 file (no triggers) written by hand can say: job 3 pending, grasps kept.
  make_version_one(db);
  ASSERT_EQ(execute_sql(db, "UPDATE build_job SET build_job_status = 'pending', build_job_grasps = 0 "
                            "WHERE build_job_id = 3"),
            "");
  std::string message;
  {
    auto store = SqliteStore::open(db, OpenMode::read_write);
    QuietObserver quiet;
    message = error_message([&] { build_database(fast_options(models()), store, quiet); });
  }
  EXPECT_NE(message.find("build job 3 ("), std::string::npos) << message;
  EXPECT_NE(message.find("pending, yet " + std::to_string(of_job) +
                         " grasp(s) of its scaled model and hand are stored"),
            std::string::npos)
      << message;
  const auto store = SqliteStore::open(db, OpenMode::read_only);
  EXPECT_EQ(store.counts().grasps, total);
  EXPECT_EQ(store.counts().jobs_pending, 1);
  const StoreCheck check = check_store(store);
  ASSERT_FALSE(check.sound());
  bool named = false;
  for (const StoreProblem& p : check.problems) named |= p.check == "job" && p.table == "build_job" && p.row == 3;
  EXPECT_TRUE(named);
}

TEST_F(BuilderFaults, AStoreAnotherBuildHoldsIsRefusedAtOnceNamingTheHolder) {
  const fs::path db = dir_->path() / "held.sqlite";
  auto store = SqliteStore::open(db, OpenMode::create);
  std::string message;
  {
    const detail::BuildLock other(db);
    QuietObserver quiet;
    message = error_message([&] { build_database(fast_options(models()), store, quiet); });
  }
  EXPECT_EQ(message.find(db.string() + ": in use by another build (pid " + std::to_string(getpid()) + " on "), 0u)
      << message;
  EXPECT_NE(message.find(" UTC)"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  EXPECT_TRUE(store.original_models().empty()) << "the refused build wrote";
  StopAtOnce stop;
  build_database(fast_options(models()), store, stop);
  EXPECT_EQ(store.original_models().size(), 2u);
}

TEST_F(BuilderFaults, AStaleLockFileDoesNotBlockAndAFinishedBuildLeavesNone) {
  const fs::path db = copy_of_built("stale.sqlite");
  const fs::path lock = db.string() + ".lock";
  std::ofstream(lock) << "pid 1 on a machine long gone since yesterday";
  {
    auto store = SqliteStore::open(db, OpenMode::read_write);
    QuietObserver quiet;
    const BuildSummary s = build_database(fast_options(models()), store, quiet);
    EXPECT_EQ(s.jobs_run, 0u);
  }
  EXPECT_FALSE(fs::exists(lock));
}

TEST_F(BuilderFaults, TheLockIsExclusiveWithinOneProcessToo) {
  const fs::path db = dir_->path() / "twice.sqlite";
  {
    const detail::BuildLock first(db);
    EXPECT_THROW(detail::BuildLock second(db), Error);
  }
  const detail::BuildLock again(db);
  EXPECT_TRUE(fs::exists(again.file()));
}

}  // namespace
}  // namespace graspdb
