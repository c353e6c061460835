// Specification of the SQLite store: every record type round-trips bit-exactly, foreign keys
// and unique names are enforced, a job's grasps and its done mark commit together, and the
// queries the planner and the statistics use return what was written.

#include "graspdb/database/sqlite_store.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>

#include "store_support.hpp"

namespace graspdb {
namespace {

using test::TempDir;

TEST(SqliteStore, OriginalModelsRoundTripEveryField) {
  TempDir dir("store");
  std::uint64_t state = 1;
  std::vector<OriginalModelRecord> written;
  {
    SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
    for (int i = 0; i < 20; ++i) {
      OriginalModelRecord m = test::random_model(state, test::numbered("m", i), {"mug", "household"});
      if (i == 3) m.label.clear();
      if (i == 4) m.descriptor.clear();
      m.id = store.insert_original_model(m);
      written.push_back(m);
    }
  }
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::read_only);
  EXPECT_EQ(store.original_models(), written);
  EXPECT_EQ(store.original_model("m7"), written[7]);
  EXPECT_EQ(store.original_model(written[9].id), written[9]);
  EXPECT_FALSE(store.original_model("m99").has_value());
}

TEST(SqliteStore, GraspsRoundTripEveryFieldBitExactly) {
  TempDir dir("store");
  std::uint64_t state = 2;
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  const auto model = store.insert_original_model(test::random_model(state, "m1", {}));
  const auto scaled = store.insert_scaled_model({0, model, "s1", 1.0, 0.05});
  const auto hand = store.ensure_hand("barrett-metal");
  const auto source = store.ensure_grasp_source("EIGENGRASPS", "planner");
  std::vector<GraspRecord> written;
  for (int i = 0; i < 200; ++i) {
    GraspRecord r{0, scaled, hand, source, test::random_grasp(state, "barrett-metal", i % 7)};
    if (i == 5) r.grasp.pregrasp_eigen.clear();
    r.id = store.insert_grasp(r);
    written.push_back(r);
  }
  const std::vector<GraspRecord> read = store.grasps(scaled, hand);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) EXPECT_TRUE(read[i] == written[i]) << "grasp " << i;
  const std::vector<GraspRecord> all = store.all_grasps();
  EXPECT_TRUE(all == written);
}

TEST(SqliteStore, EveryOtherRecordTypeRoundTrips) {
  TempDir dir("store");
  std::uint64_t state = 3;
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  const auto a = store.insert_original_model(test::random_model(state, "a", {"x"}));
  const auto b = store.insert_original_model(test::random_model(state, "b", {"y"}));
  ScaledModelRecord s{0, a, "a_1", 1.25, 0.0625};
  s.id = store.insert_scaled_model(s);
  EXPECT_EQ(store.scaled_models(), std::vector<ScaledModelRecord>{s});
  EXPECT_EQ(store.scaled_model(s.id), s);

  const auto h = store.ensure_hand("human");
  EXPECT_EQ(store.ensure_hand("human"), h);
  EXPECT_EQ(store.hands(), (std::vector<HandRecord>{{h, "human"}}));
  const auto gs = store.ensure_grasp_source("HUMAN", "recorded by people");
  EXPECT_EQ(store.ensure_grasp_source("HUMAN", "ignored"), gs);
  EXPECT_EQ(store.grasp_sources(), (std::vector<GraspSourceRecord>{{gs, "HUMAN", "recorded by people"}}));

  const auto df = store.ensure_distance_function("ZERNIKE", "L2");
  EXPECT_EQ(store.distance_functions(), (std::vector<DistanceFunctionRecord>{{df, "ZERNIKE", "L2"}}));
  std::vector<NeighbourRecord> ns{{0, 0, b, 0, 0.25}};
  store.replace_neighbours(a, df, ns);
  const auto read = store.neighbours(a, df);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].neighbour_original_model_id, b);
  EXPECT_EQ(read[0].distance, 0.25);
  EXPECT_EQ(store.all_neighbours(), read);

  const auto pca = store.ensure_alignment_method("PCA");
  EXPECT_EQ(store.alignment_methods(), (std::vector<AlignmentMethodRecord>{{pca, "PCA"}}));
  AlignmentRecord al{0, a, b, pca, test::random_pose(state)};
  al.id = store.insert_alignment(al);
  ASSERT_EQ(store.alignments().size(), 1u);
  EXPECT_TRUE(store.alignments()[0] == al);

  BuildJobRecord job{0, s.id, h, JobStatus::pending, 0xFEDCBA9876543210ull, 0.0, 0, 0};
  job.id = store.insert_job(job);
  EXPECT_EQ(store.jobs(), std::vector<BuildJobRecord>{job});
  EXPECT_EQ(store.job(s.id, h), job);

  store.set_meta("model_root", "/data/models");
  store.set_meta("model_root", "/data/models2");
  EXPECT_EQ(store.meta("model_root"), "/data/models2");
  EXPECT_FALSE(store.meta("nothing").has_value());
  EXPECT_EQ(store.meta("schema_version"), std::to_string(SqliteStore::schema_version));
}

TEST(SqliteStore, NeighboursComeNearestFirstUpToTheLimitAndReplaceAtomically) {
  TempDir dir("store");
  std::uint64_t state = 4;
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 30; ++i) {
    ids.push_back(store.insert_original_model(test::random_model(state, test::numbered("m", i), {})));
  }
  const auto df = store.ensure_distance_function("ZERNIKE", "");
  std::vector<NeighbourRecord> ns;
  for (int i = 1; i < 30; ++i) ns.push_back({0, 0, ids[static_cast<std::size_t>(i)], 0, 30.0 - i});
  store.replace_neighbours(ids[0], df, ns);
  const auto near = store.neighbours(ids[0], df);
  ASSERT_EQ(near.size(), 25u);
  EXPECT_EQ(near.front().neighbour_original_model_id, ids[29]);
  EXPECT_TRUE(std::is_sorted(near.begin(), near.end(),
                             [](const auto& x, const auto& y) { return x.distance < y.distance; }));
  EXPECT_EQ(store.neighbours(ids[0], df, 3).size(), 3u);
  // A bad record (unknown neighbour) leaves the old list in place.
  std::vector<NeighbourRecord> bad{{0, 0, ids[1], 0, 1.0}, {0, 0, 999999, 0, 2.0}};
  EXPECT_THROW(store.replace_neighbours(ids[0], df, bad), Error);
  EXPECT_EQ(store.neighbours(ids[0], df, 100).size(), 29u);
}

TEST(SqliteStore, ScaledModelsOfAModelComeByRadiusAndModelsByTag) {
  TempDir dir("store");
  std::uint64_t state = 5;
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  const auto a = store.insert_original_model(test::random_model(state, "a", {"mug", "household"}));
  const auto b = store.insert_original_model(test::random_model(state, "b", {"bottle", "household"}));
  store.insert_scaled_model({0, a, "a2", 1.5, 0.09});
  store.insert_scaled_model({0, a, "a0", 0.75, 0.03});
  store.insert_scaled_model({0, a, "a1", 1.0, 0.04});
  const auto of = store.scaled_models_of(a);
  ASSERT_EQ(of.size(), 3u);
  EXPECT_EQ(of[0].name, "a0");
  EXPECT_EQ(of[1].name, "a1");
  EXPECT_EQ(of[2].name, "a2");
  EXPECT_TRUE(store.scaled_models_of(b).empty());
  EXPECT_EQ(store.original_models_tagged("household"), (std::vector<std::int64_t>{a, b}));
  EXPECT_EQ(store.original_models_tagged("mug"), (std::vector<std::int64_t>{a}));
  EXPECT_TRUE(store.original_models_tagged("car").empty());
}

TEST(SqliteStore, MissingForeignKeysAndDuplicateNamesAreRefused) {
  TempDir dir("store");
  std::uint64_t state = 6;
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  const auto a = store.insert_original_model(test::random_model(state, "a", {}));
  EXPECT_THROW(store.insert_original_model(test::random_model(state, "a", {})), Error);
  EXPECT_THROW(store.insert_scaled_model({0, a + 100, "s", 1.0, 0.05}), Error);
  const auto s = store.insert_scaled_model({0, a, "s", 1.0, 0.05});
  EXPECT_THROW(store.insert_scaled_model({0, a, "s", 1.25, 0.05}), Error);   // same name
  EXPECT_THROW(store.insert_scaled_model({0, a, "t", 1.0, 0.05}), Error);    // same scale
  EXPECT_THROW(store.insert_hand({0, ""}), Error);
  const auto h = store.ensure_hand("human");
  EXPECT_THROW(store.insert_hand({0, "human"}), Error);
  EXPECT_THROW(store.insert_hand({h, "other"}), Error);                      // same id
  const auto src = store.ensure_grasp_source("EIGENGRASPS", "");
  GraspRecord g{0, s, h, src, test::random_grasp(state, "human")};
  g.hand_id = h + 5;
  EXPECT_THROW(store.insert_grasp(g), Error);
  g.hand_id = h;
  g.grasp_source_id = src + 5;
  EXPECT_THROW(store.insert_grasp(g), Error);
  g.grasp_source_id = src;
  g.scaled_model_id = s + 5;
  EXPECT_THROW(store.insert_grasp(g), Error);
  g.scaled_model_id = s;
  g.grasp.hand = "barrett-metal";
  EXPECT_THROW(store.insert_grasp(g), Error);   // names another hand than hand_id
  EXPECT_THROW(store.insert_job({0, s, h + 7, JobStatus::pending, 1, 0, 0, 0}), Error);
  store.insert_job({0, s, h, JobStatus::pending, 1, 0, 0, 0});
  EXPECT_THROW(store.insert_job({0, s, h, JobStatus::pending, 2, 0, 0, 0}), Error);
  EXPECT_THROW(store.insert_original_model(test::random_model(state, "b", {"two words"})), Error);
  try {
    store.insert_scaled_model({0, a + 100, "u", 1.0, 0.05});
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("FOREIGN KEY"), std::string::npos) << e.what();
    EXPECT_EQ(e.input(), (dir / "db.sqlite").string());
  }
  EXPECT_TRUE(store.all_grasps().empty());
}

TEST(SqliteStore, CompleteJobCommitsGraspsAndDoneMarkTogether) {
  TempDir dir("store");
  std::uint64_t state = 7;
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  const auto a = store.insert_original_model(test::random_model(state, "a", {}));
  const auto s = store.insert_scaled_model({0, a, "s", 1.0, 0.05});
  const auto h = store.ensure_hand("human");
  const auto src = store.ensure_grasp_source("EIGENGRASPS", "");
  const auto job = store.insert_job({0, s, h, JobStatus::pending, 42, 0, 0, 0});
  std::vector<GraspRecord> grasps;
  for (int i = 0; i < 15; ++i) grasps.push_back({0, 0, 0, src, test::random_grasp(state, "human")});
  // The last grasp names a missing source: nothing of the job is committed.
  grasps.back().grasp_source_id = src + 9;
  EXPECT_THROW(store.complete_job(job, 3.5, 1000, grasps), Error);
  EXPECT_TRUE(store.all_grasps().empty());
  ASSERT_EQ(store.pending_jobs().size(), 1u);
  EXPECT_EQ(store.pending_jobs()[0].status, JobStatus::pending);
  // Fixed, the job completes with all its grasps.
  grasps.back().grasp_source_id = src;
  store.complete_job(job, 3.5, 1000, grasps);
  EXPECT_EQ(store.grasps(s, h).size(), 15u);
  EXPECT_TRUE(store.pending_jobs().empty());
  const BuildJobRecord done = store.jobs().at(0);
  EXPECT_EQ(done.status, JobStatus::done);
  EXPECT_EQ(done.grasps, 15);
  EXPECT_EQ(done.evaluations, 1000);
  EXPECT_EQ(done.seconds, 3.5);
  EXPECT_EQ(done.seed, 42u);
  // A done job cannot complete twice (no duplicated grasps on a resumed build).
  EXPECT_THROW(store.complete_job(job, 1.0, 1, grasps), Error);
  EXPECT_EQ(store.grasps(s, h).size(), 15u);
  EXPECT_THROW(store.complete_job(job + 100, 1.0, 1, grasps), Error);
}

TEST(SqliteStore, TransactionsCommitExplicitlyAndRollBackOtherwise) {
  TempDir dir("store");
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  {
    auto t = store.transaction();
    store.ensure_hand("human");
    EXPECT_THROW(store.transaction(), Error);
  }
  EXPECT_TRUE(store.hands().empty());
  {
    auto t = store.transaction();
    store.ensure_hand("human");
    store.ensure_hand("barrett-metal");
    t.commit();
  }
  EXPECT_EQ(store.hands().size(), 2u);
  // complete_job nests inside an open transaction and still rolls back on its own failure.
  std::uint64_t state = 8;
  const auto a = store.insert_original_model(test::random_model(state, "a", {}));
  const auto s = store.insert_scaled_model({0, a, "s", 1.0, 0.05});
  const auto job = store.insert_job({0, s, *store.hand_id("human"), JobStatus::pending, 1, 0, 0, 0});
  {
    auto t = store.transaction();
    std::vector<GraspRecord> bad{{0, 0, 0, 12345, test::random_grasp(state, "human")}};
    EXPECT_THROW(store.complete_job(job, 1, 1, bad), Error);
    store.set_meta("inside", "yes");
    t.commit();
  }
  EXPECT_EQ(store.meta("inside"), "yes");
  EXPECT_EQ(store.pending_jobs().size(), 1u);
}

TEST(SqliteStore, CountsAreThePapersTableOne) {
  TempDir dir("store");
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  test::fill_store(store, 3, 4, 9);
  store.ensure_hand("barrett-metal");
  const SqliteStore::Counts c = store.counts();
  EXPECT_EQ(c.original_models, 3);
  EXPECT_EQ(c.scaled_models, 6);
  EXPECT_EQ(c.hands, 3);
  EXPECT_EQ(c.grasps, 3 * 2 * 2 * 4);
  EXPECT_EQ(c.jobs_done, 12);
  EXPECT_EQ(c.jobs_pending, 0);
  double seconds = 0;
  for (const auto& j : store.jobs()) seconds += j.seconds;
  EXPECT_DOUBLE_EQ(c.job_seconds, seconds);
  using Pair = std::pair<std::string, std::int64_t>;
  EXPECT_EQ(c.grasps_per_hand,
            (std::vector<Pair>{{"barrett-metal", 0}, {"barrett-rubber", 24}, {"human", 24}}));
}

TEST(SqliteStore, AReaderSeesWhatAWriterCommitted) {
  TempDir dir("store");
  SqliteStore writer = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  writer.ensure_hand("human");
  SqliteStore reader = SqliteStore::open(dir / "db.sqlite", OpenMode::read_only);
  EXPECT_EQ(reader.hands().size(), 1u);
  {
    auto t = writer.transaction();
    writer.ensure_hand("barrett-metal");
    EXPECT_EQ(reader.hands().size(), 1u);   // not yet committed
    t.commit();
  }
  EXPECT_EQ(reader.hands().size(), 2u);
  EXPECT_THROW(reader.ensure_hand("x"), Error);   // read-only
}

// Runs `body` in a child process that then kills itself with SIGKILL (no destructor, no
// close, no checkpoint), and waits for it.
template <class Body>
void in_killed_child(Body body) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    body();
    raise(SIGKILL);
    _exit(3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);
}

TEST(SqliteStore, AProcessKilledMidJobLosesOnlyTheUncommittedJob) {
  TempDir dir("store");
  const auto file = dir / "db.sqlite";
  std::uint64_t state = 10;
  std::int64_t first = 0, second = 0, hand = 0, source = 0;
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    const auto a = store.insert_original_model(test::random_model(state, "a", {}));
    const auto s = store.insert_scaled_model({0, a, "s", 1.0, 0.05});
    const auto t = store.insert_scaled_model({0, a, "t", 1.5, 0.07});
    hand = store.ensure_hand("human");
    source = store.ensure_grasp_source("EIGENGRASPS", "");
    first = store.insert_job({0, s, hand, JobStatus::pending, 1, 0, 0, 0});
    second = store.insert_job({0, t, hand, JobStatus::pending, 2, 0, 0, 0});
  }
  std::vector<GraspRecord> grasps;
  for (int i = 0; i < 15; ++i) grasps.push_back({0, 0, 0, source, test::random_grasp(state, "human")});
  // The first job commits, then the process dies with the second one's transaction open.
  in_killed_child([&] {
    SqliteStore store = SqliteStore::open(file, OpenMode::read_write);
    store.complete_job(first, 2.0, 10, grasps);
    auto t = store.transaction();
    store.complete_job(second, 3.0, 10, grasps);
    raise(SIGKILL);
  });
  SqliteStore store = SqliteStore::open(file, OpenMode::read_write);
  const auto jobs = store.jobs();
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].status, JobStatus::done);
  EXPECT_EQ(jobs[1].status, JobStatus::pending);
  EXPECT_EQ(store.counts().grasps, 15);
  const auto stored = store.grasps(jobs[0].scaled_model_id, hand);
  ASSERT_EQ(stored.size(), 15u);
  for (std::size_t i = 0; i < stored.size(); ++i) EXPECT_TRUE(same_grasp(stored[i].grasp, grasps[i].grasp));
  // The resumed run completes the pending job once.
  store.complete_job(second, 3.0, 10, grasps);
  EXPECT_EQ(store.counts().grasps, 30);
  EXPECT_EQ(store.counts().jobs_pending, 0);
}

}  // namespace
}  // namespace graspdb
