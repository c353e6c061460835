// Specification of crash safety, through the real `graspdb build` process: killed with
// SIGKILL after its first jobs, the database holds exactly the grasps of its done jobs and
// none of the others'; run again it finishes with the content of an uninterrupted build (same
// grasps, no duplicates; the killed build's lock file does not block it). SIGINT stops it
// cleanly with exit status 130, and it resumes the same. A build into a file another build
// holds exits at once with status 1 and one line naming the holder.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string_view>
#include <thread>

#include "builder_support.hpp"
#include "graspdb/database/detail/build_lock.hpp"

extern char** environ;

namespace graspdb {
namespace {

using namespace graspdb::test;

#ifndef GRASPDB_CLI
#define GRASPDB_CLI ""  // built without the CLI: the tests skip
#endif

constexpr std::size_t total_jobs = 4;  // 2 models x 2 scales x 1 hand

/// The CLI's settings; the planner options are the defaults (the CLI has no flags for them).
BuildOptions cli_options(const fs::path& models) {
  BuildOptions o = fast_options(models);
  o.planner = EigengraspPlannerOptions{};
  return o;
}

/// Starts `graspdb build` on `models` into `db`, its output into `log`.
pid_t start_build(const fs::path& models, const fs::path& db, const fs::path& log) {
  const BuildOptions o = cli_options(models);
  std::vector<std::string> words{GRASPDB_CLI, "build", "--models", models.string(), "--db", db.string(),
                                 "--hands", o.hands[0], "--scales", "1,1.25", "--grasps", "1",
                                 "--threads", "1", "--seed", std::to_string(o.seed),
                                 "--time-limit", "300", "--json"};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, GRASPDB_CLI, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0) << "cannot start " << GRASPDB_CLI;
  return rc == 0 ? pid : -1;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

/// Done jobs in `db` as another process sees them; -1 while it cannot be read yet.
std::int64_t done_jobs(const fs::path& db) {
  try {
    const auto store = SqliteStore::open(db, OpenMode::read_only);
    return store.counts().jobs_done;
  } catch (const Error&) {
    return -1;
  }
}

/// Polls until `db` has at least `count` done jobs (or the child ended, or 120 s passed).
std::int64_t wait_for_done(const fs::path& db, std::int64_t count, pid_t child) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::int64_t done = done_jobs(db);
    if (done >= count) return done;
    int status = 0;
    if (waitpid(child, &status, WNOHANG) == child) {
      ADD_FAILURE() << "the build ended before " << count << " jobs were done";
      return done;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "timed out waiting for " << count << " done jobs";
  return done_jobs(db);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every done job holds exactly its counted grasps, every pending one none.
void expect_consistent(const fs::path& db) {
  const auto store = SqliteStore::open(db, OpenMode::read_only);
  std::int64_t sum = 0;
  for (const BuildJobRecord& j : store.jobs()) {
    const auto grasps = store.grasps(j.scaled_model_id, j.hand_id);
    if (j.status == JobStatus::done) {
      EXPECT_EQ(static_cast<std::int64_t>(grasps.size()), j.grasps);
      sum += j.grasps;
    } else {
      EXPECT_TRUE(grasps.empty());
    }
  }
  EXPECT_EQ(store.counts().grasps, sum);
}

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string_view(GRASPDB_CLI).empty()) GTEST_SKIP() << "built without the graspdb CLI";
  }
  static void SetUpTestSuite() {
    if (std::string_view(GRASPDB_CLI).empty()) return;
    dir_ = std::make_unique<TempDir>("resume");
    write_models(dir_->path() / "models", {2, 19});
    auto store = SqliteStore::open(dir_->path() / "reference.sqlite", OpenMode::create);
    QuietObserver quiet;
    build_database(cli_options(dir_->path() / "models"), store, quiet);
    reference_ = std::make_unique<Content>(content_of(store));
  }
  static void TearDownTestSuite() {
    reference_.reset();
    dir_.reset();
  }
  static std::unique_ptr<TempDir> dir_;
  static std::unique_ptr<Content> reference_;
};
std::unique_ptr<TempDir> Resume::dir_;
std::unique_ptr<Content> Resume::reference_;

TEST_F(Resume, AfterSigkillTheBuildResumesToTheContentOfAnUninterruptedOne) {
  ASSERT_EQ(reference_->jobs.size(), total_jobs);
  const fs::path models = dir_->path() / "models";
  const fs::path db = dir_->path() / "killed.sqlite";
  const pid_t child = start_build(models, db, dir_->path() / "killed.log");
  ASSERT_GT(child, 0);
  const std::int64_t seen = wait_for_done(db, 1, child);
  kill(child, SIGKILL);
  const int status = wait_for(child);
  ASSERT_TRUE(WIFSIGNALED(status)) << read_text(dir_->path() / "killed.log");
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  // The killed build's lock file stays behind, unlocked: it must not block the next build.
  EXPECT_TRUE(fs::exists(db.string() + ".lock"));
  const std::int64_t done = done_jobs(db);
  EXPECT_GE(done, seen);
  ASSERT_LT(done, static_cast<std::int64_t>(total_jobs)) << "the build finished before it was killed";
  expect_consistent(db);

  const pid_t again = start_build(models, db, dir_->path() / "resumed.log");
  ASSERT_GT(again, 0);
  const int resumed = wait_for(again);
  const std::string log = read_text(dir_->path() / "resumed.log");
  ASSERT_TRUE(WIFEXITED(resumed) && WEXITSTATUS(resumed) == 0) << log;
  EXPECT_NE(log.find("\"jobs_run\":" + std::to_string(total_jobs - static_cast<std::size_t>(done))),
            std::string::npos)
      << log;
  expect_consistent(db);
  EXPECT_FALSE(fs::exists(db.string() + ".lock"));
  const auto store = SqliteStore::open(db, OpenMode::read_only);
  const Content content = content_of(store);
  EXPECT_EQ(content.jobs, reference_->jobs);
  EXPECT_EQ(content.grasps, reference_->grasps);
  EXPECT_EQ(content.grasp_count, reference_->grasp_count);
  EXPECT_EQ(content, *reference_);
}

TEST_F(Resume, SigintStopsCleanlyWithStatus130AndTheBuildResumes) {
  const fs::path models = dir_->path() / "models";
  const fs::path db = dir_->path() / "interrupted.sqlite";
  const pid_t child = start_build(models, db, dir_->path() / "interrupted.log");
  ASSERT_GT(child, 0);
  wait_for_done(db, 1, child);
  kill(child, SIGINT);
  const int status = wait_for(child);
  const std::string log = read_text(dir_->path() / "interrupted.log");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 130) << log;
  EXPECT_NE(log.find("\"interrupted\":true"), std::string::npos) << log;
  expect_consistent(db);
  EXPECT_LT(done_jobs(db), static_cast<std::int64_t>(total_jobs));

  const pid_t again = start_build(models, db, dir_->path() / "interrupted_resumed.log");
  ASSERT_GT(again, 0);
  const int resumed = wait_for(again);
  ASSERT_TRUE(WIFEXITED(resumed) && WEXITSTATUS(resumed) == 0)
      << read_text(dir_->path() / "interrupted_resumed.log");
  const auto store = SqliteStore::open(db, OpenMode::read_only);
  EXPECT_EQ(content_of(store), *reference_);
}

TEST_F(Resume, ABuildIntoAFileAnotherBuildHoldsExitsAtOnceWithOneLineNamingIt) {
  const fs::path models = dir_->path() / "models";
  const fs::path db = dir_->path() / "held.sqlite";
  const fs::path log = dir_->path() / "held.log";
  {
    const detail::BuildLock holder(db);  // this process plays the first build
    const pid_t second = start_build(models, db, log);
    ASSERT_GT(second, 0);
    const int status = wait_for(second);
    const std::string text = read_text(log);
    ASSERT_TRUE(WIFEXITED(status)) << text;
    EXPECT_EQ(WEXITSTATUS(status), 1) << text;
    const std::string expected = "graspdb build: " + db.string() + ": in use by another build (pid " +
                                 std::to_string(getpid()) + " on ";
    EXPECT_EQ(text.find(expected), 0u) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_EQ(done_jobs(db), 0);
  }
  // Released, the same command builds.
  const pid_t again = start_build(models, db, log);
  ASSERT_GT(again, 0);
  const int status = wait_for(again);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_text(log);
  const auto store = SqliteStore::open(db, OpenMode::read_only);
  EXPECT_EQ(content_of(store), *reference_);
}

}  // namespace
}  // namespace graspdb
