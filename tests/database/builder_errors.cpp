// Specification of the builder's refusals: bad options (unknown hand with the known ones
// listed, shards 3/2 and 0/2, no scales, zero grasps), a missing models directory, a
// malformed model (refused before anything is written), and a database built with other
// settings, from another directory or from models that changed since.

#include "graspdb/database/builder.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "builder_support.hpp"

namespace graspdb {
namespace {

using namespace graspdb::test;

std::string build_error(const BuildOptions& o, const fs::path& db) {
  auto store = SqliteStore::open(db, OpenMode::create);
  StopAtOnce stop;
  try {
    build_database(o, store, stop);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no Error thrown";
  return {};
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class BuilderErrors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>("errors");
    write_models(dir_->path() / "models", {2, 8});
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static fs::path models() { return dir_->path() / "models"; }
  static std::unique_ptr<TempDir> dir_;
};
std::unique_ptr<TempDir> BuilderErrors::dir_;

TEST_F(BuilderErrors, UnknownHandIsRefusedListingTheKnownOnes) {
  BuildOptions o = fast_options(models());
  o.hands = {"barrett-rubber", "shadow"};
  const std::string e = build_error(o, dir_->path() / "hand.sqlite");
  EXPECT_TRUE(has(e, "shadow")) << e;
  EXPECT_TRUE(has(e, "known hands: barrett-metal, barrett-rubber, human")) << e;
}

TEST_F(BuilderErrors, ShardsOutsideOneToNAreRefused) {
  for (const Shard bad : {Shard{3, 2}, Shard{0, 2}, Shard{1, 0}}) {
    BuildOptions o = fast_options(models());
    o.shard = bad;
    const std::string e = build_error(o, dir_->path() / "shard.sqlite");
    EXPECT_TRUE(has(e, "1 <= I <= N")) << e;
  }
}

TEST_F(BuilderErrors, EmptyOrInvalidSettingsAreRefused) {
  BuildOptions o = fast_options(models());
  o.scales = {};
  EXPECT_TRUE(has(build_error(o, dir_->path() / "opt.sqlite"), "scale"));
  o = fast_options(models());
  o.scales = {1.0, -0.5};
  EXPECT_TRUE(has(build_error(o, dir_->path() / "opt.sqlite"), "positive"));
  o = fast_options(models());
  o.grasps = 0;
  EXPECT_TRUE(has(build_error(o, dir_->path() / "opt.sqlite"), "grasps"));
  o = fast_options(models());
  o.hands = {};
  EXPECT_TRUE(has(build_error(o, dir_->path() / "opt.sqlite"), "hand"));
}

TEST_F(BuilderErrors, MissingModelsDirectoryIsRefused) {
  const std::string e = build_error(fast_options(dir_->path() / "absent"), dir_->path() / "absent.sqlite");
  EXPECT_TRUE(has(e, "absent")) << e;
  EXPECT_TRUE(has(e, "does not exist")) << e;
}

TEST_F(BuilderErrors, MalformedModelAbortsBeforeAnythingIsWritten) {
  const fs::path bad = dir_->path() / "bad_models";
  write_models(bad, {2});
  std::ofstream(bad / "m7.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1\n";
  const fs::path db = dir_->path() / "malformed.sqlite";
  const std::string e = build_error(fast_options(bad), db);
  EXPECT_TRUE(has(e, "m7.off")) << e;
  const auto store = SqliteStore::open(db, OpenMode::read_only);
  EXPECT_TRUE(store.original_models().empty());
  EXPECT_TRUE(store.jobs().empty());
}

TEST_F(BuilderErrors, ADatabaseOfOtherSettingsOrModelsIsRefused) {
  const fs::path db = dir_->path() / "settings.sqlite";
  {
    auto store = SqliteStore::open(db, OpenMode::create);
    StopAtOnce stop;
    build_database(fast_options(models()), store, stop);
  }
  BuildOptions o = fast_options(models());
  o.seed = 6;
  std::string e = build_error(o, db);
  EXPECT_TRUE(has(e, "build.seed") && has(e, "was built with 5, this build asks for 6")) << e;
  o = fast_options(models());
  o.grasps = 2;
  e = build_error(o, db);
  EXPECT_TRUE(has(e, "build.grasps")) << e;
  o = fast_options(models());
  o.planner.polish = false;
  e = build_error(o, db);
  EXPECT_TRUE(has(e, "build.planner")) << e;
  // The same models in another directory.
  const fs::path elsewhere = dir_->path() / "models_copy";
  write_models(elsewhere, {2, 8});
  e = build_error(fast_options(elsewhere), db);
  EXPECT_TRUE(has(e, "model_root") && has(e, "models_copy")) << e;
  // A model edited since the first build.
  {
    ObjectModel m = generate_model(8, 2);
    write_off(m.mesh, models() / "m8.off");
  }
  e = build_error(fast_options(models()), db);
  EXPECT_TRUE(has(e, "changed since the first build")) << e;
  // Nothing of it touched the database: its jobs are still the first run's four pending ones.
  const auto store = SqliteStore::open(db, OpenMode::read_only);
  EXPECT_EQ(store.jobs().size(), 4u);
  EXPECT_EQ(store.counts().jobs_pending, 4);
  write_models(models(), {2, 8});  // restore for the other tests
}

TEST_F(BuilderErrors, AStoreWithModelsButNoBuildSettingsIsRefused) {
  const fs::path db = dir_->path() / "foreign.sqlite";
  {
    auto store = SqliteStore::open(db, OpenMode::create);
    OriginalModelRecord r;
    r.name = "m2";
    r.geometry_path = "m2.off";
    store.insert_original_model(r);
  }
  const std::string e = build_error(fast_options(models()), db);
  EXPECT_TRUE(has(e, "not a database made by graspdb build")) << e;
}

}  // namespace
}  // namespace graspdb
