// Specification of a build: every job done with the grasps its record counts, each grasp
// form closure and reproduced by re-evaluating its contacts and re-developing its stored
// pre-grasp on the scaled mesh; the model, scaled-model, neighbour and meta rows; a second
// call on a finished database runs nothing; the same seed gives the same content at any
// thread count; a later call with a new scale adds its rows and jobs.

#include "graspdb/database/builder.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <set>

#include "builder_support.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/planner/energy.hpp"

namespace graspdb {
namespace {

using namespace graspdb::test;

class SmallBuild : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>("build");
    write_models(dir_->path() / "models", {2, 8, 19});
    auto store = SqliteStore::open(dir_->path() / "a.sqlite", OpenMode::create);
    QuietObserver quiet;
    summary_ = build_database(fast_options(dir_->path() / "models"), store, quiet);
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static SqliteStore store() { return SqliteStore::open(dir_->path() / "a.sqlite", OpenMode::read_write); }
  static std::unique_ptr<TempDir> dir_;
  static BuildSummary summary_;
};
std::unique_ptr<TempDir> SmallBuild::dir_;
BuildSummary SmallBuild::summary_;

TEST_F(SmallBuild, RunsEveryJobAndStoresTheGraspsItsRecordCounts) {
  EXPECT_EQ(summary_.jobs_run, 6u);  // 3 models x 2 scales x 1 hand
  EXPECT_EQ(summary_.jobs_done, 6u);
  EXPECT_EQ(summary_.jobs_pending, 0u);
  EXPECT_FALSE(summary_.interrupted);
  const SqliteStore s = store();
  std::int64_t total = 0;
  for (const BuildJobRecord& j : s.jobs()) {
    EXPECT_EQ(j.status, JobStatus::done);
    EXPECT_EQ(j.grasps, 1);  // the planner found the one asked for
    EXPECT_GT(j.evaluations, 0);
    EXPECT_GT(j.seconds, 0.0);
    EXPECT_EQ(static_cast<std::int64_t>(s.grasps(j.scaled_model_id, j.hand_id).size()), j.grasps);
    total += j.grasps;
  }
  EXPECT_EQ(summary_.grasps, total);
  EXPECT_EQ(summary_.grasps_run, total);
  EXPECT_EQ(s.counts().grasps, total);
}

TEST_F(SmallBuild, StoredGraspsAreFormClosureAndReproduceOnTheScaledMesh) {
  const SqliteStore s = store();
  const fs::path root = *s.meta("model_root");
  std::map<std::int64_t, OriginalModelRecord> models;
  for (const OriginalModelRecord& m : s.original_models()) models[m.id] = m;
  const auto& hand = shared_hand<Barrett<Rubber>>();
  using H = Barrett<Rubber>;
  HandScratch<H> scratch;
  const AutograspEnergy<H> develop(ChildQuality::epsilon);
  int checked = 0;
  for (const ScaledModelRecord& sm : s.scaled_models()) {
    const OriginalModelRecord& m = models.at(sm.original_model_id);
    const Object object(scaled_model_mesh(load_mesh(root / m.geometry_path), m.rescale, sm.scale));
    EXPECT_NEAR(object.approximate_radius(), sm.approximate_radius, 1e-12);
    for (const GraspRecord& r : s.grasps(sm.id, *s.hand_id("barrett-rubber"))) {
      const Grasp& g = r.grasp;
      EXPECT_EQ(g.hand, "barrett-rubber");
      EXPECT_GT(g.epsilon, 0.0);
      const auto q = hand_grasp_quality(hand, object, g.contacts, scratch, VolumePolicy::always);
      EXPECT_TRUE(q.form_closure);
      EXPECT_NEAR(q.epsilon, g.epsilon, 1e-12);
      typename Hand<H>::Amplitudes a;
      for (int e = 0; e < a.size(); ++e) a[e] = g.pregrasp_eigen[static_cast<std::size_t>(e)];
      const auto outcome = develop.develop(
          hand, object, HandState<H>::at(hand, g.pregrasp_pose, eigengrasp_to_dofs(hand, a)), scratch, true);
      EXPECT_NEAR(outcome.quality.epsilon, g.epsilon, 1e-12);
      EXPECT_TRUE(outcome.closed.pose.isApprox(g.grasp_pose, 1e-12));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
}

TEST_F(SmallBuild, RecordsModelsScaledModelsNeighboursAndSettings) {
  const SqliteStore s = store();
  const auto models = s.original_models();
  ASSERT_EQ(models.size(), 3u);
  std::map<std::string, OriginalModelRecord> by_name;
  for (const auto& m : models) by_name[m.name] = m;
  ASSERT_TRUE(by_name.count("m2") && by_name.count("m8") && by_name.count("m19"));
  EXPECT_EQ(by_name["m2"].geometry_path, "m2.off");
  EXPECT_EQ(by_name["m2"].label, (Label{"sphere", "primitive"}));
  EXPECT_EQ(by_name["m8"].label.front(), "mug");
  for (const auto& m : models) {
    EXPECT_EQ(m.descriptor.size(), zernike_descriptor_size());
    EXPECT_GE(m.approximate_radius, 0.03 - 1e-12);
    EXPECT_LE(m.approximate_radius, 0.08 + 1e-12);
    EXPECT_NEAR(m.principal_axes.determinant(), 1.0, 1e-12);
    const auto scaled = s.scaled_models_of(m.id);
    ASSERT_EQ(scaled.size(), 2u);
    EXPECT_EQ(scaled[0].scale, 1.0);
    EXPECT_EQ(scaled[1].scale, 1.25);
    EXPECT_EQ(scaled[0].approximate_radius, m.approximate_radius);
    EXPECT_NEAR(scaled[1].approximate_radius, 1.25 * m.approximate_radius, 1e-12);
  }
  EXPECT_EQ(fs::path(*s.meta("model_root")), fs::absolute(dir_->path() / "models").lexically_normal());
  EXPECT_EQ(*s.meta("build.seed"), "5");
  EXPECT_EQ(*s.meta("build.grasps"), "1");
  // ZERNIKE: every other model, nearest first; PSB: the other sphere for each sphere.
  const std::int64_t zernike = *s.distance_function_id("ZERNIKE");
  const std::int64_t psb = *s.distance_function_id("PSB");
  for (const auto& m : models) {
    const auto n = s.neighbours(m.id, zernike);
    ASSERT_EQ(n.size(), 2u);
    EXPECT_LE(n[0].distance, n[1].distance);
    EXPECT_NE(n[0].neighbour_original_model_id, m.id);
    EXPECT_NEAR(n[0].distance,
                (Eigen::Map<const Eigen::VectorXd>(m.descriptor.data(), 121) -
                 Eigen::Map<const Eigen::VectorXd>(
                     s.original_model(n[0].neighbour_original_model_id)->descriptor.data(), 121))
                    .norm(),
                1e-12);
  }
  const auto sphere_psb = s.neighbours(by_name["m2"].id, psb);
  ASSERT_EQ(sphere_psb.size(), 1u);
  EXPECT_EQ(sphere_psb[0].neighbour_original_model_id, by_name["m19"].id);
  EXPECT_TRUE(s.neighbours(by_name["m8"].id, psb).empty());
  ASSERT_EQ(s.grasp_sources().size(), 1u);
  EXPECT_EQ(s.grasp_sources()[0].name, "EIGENGRASPS");
}

TEST_F(SmallBuild, ASecondCallOnAFinishedDatabaseRunsNothingAndChangesNothing) {
  SqliteStore s = store();
  const Content before = content_of(s);
  QuietObserver quiet;
  const BuildSummary again = build_database(fast_options(dir_->path() / "models"), s, quiet);
  EXPECT_EQ(again.jobs_run, 0u);
  EXPECT_EQ(again.jobs_done, 6u);
  EXPECT_EQ(content_of(s), before);
}

TEST_F(SmallBuild, SameSeedSameContentAtAnyThreadCount) {
  BuildOptions o = fast_options(dir_->path() / "models");
  o.threads = 1;
  auto other = SqliteStore::open(dir_->path() / "b.sqlite", OpenMode::create);
  QuietObserver quiet;
  build_database(o, other, quiet);
  const SqliteStore s = store();
  const Content a = content_of(s);
  const Content b = content_of(other);
  EXPECT_EQ(a.models, b.models);
  EXPECT_EQ(a.scaled, b.scaled);
  EXPECT_EQ(a.neighbours, b.neighbours);
  EXPECT_EQ(a.jobs, b.jobs);
  EXPECT_EQ(a.grasps, b.grasps);
  EXPECT_EQ(a.grasp_count, 6);
}

TEST_F(SmallBuild, ANewScaleOnALaterCallAddsItsScaledModelsAndJobs) {
  // Into a copy, stopped before any job runs: only the rows are written.
  const fs::path copy = dir_->path() / "c.sqlite";
  {
    auto s = SqliteStore::open(copy, OpenMode::create);
    StopAtOnce stop;
    const BuildSummary first = build_database(fast_options(dir_->path() / "models"), s, stop);
    EXPECT_TRUE(first.interrupted);
    EXPECT_EQ(first.jobs_run, 0u);
    EXPECT_EQ(first.jobs_pending, 6u);
  }
  auto s = SqliteStore::open(copy, OpenMode::read_write);
  BuildOptions o = fast_options(dir_->path() / "models");
  o.scales = {1.0, 1.25, 1.5};
  o.hands = {"barrett-rubber", "human"};
  StopAtOnce stop;
  const BuildSummary second = build_database(o, s, stop);
  EXPECT_EQ(second.jobs_pending, 18u);  // 3 models x 3 scales x 2 hands
  EXPECT_EQ(s.scaled_models().size(), 9u);
  EXPECT_EQ(s.hands().size(), 2u);
  std::set<std::pair<std::int64_t, std::int64_t>> unique;
  for (const BuildJobRecord& j : s.jobs()) unique.insert({j.scaled_model_id, j.hand_id});
  EXPECT_EQ(unique.size(), 18u);
}

}  // namespace
}  // namespace graspdb
