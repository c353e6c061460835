// Specification of sharding: every shard's database lists all jobs, each shard runs its own
// (position modulo N in the (model, scale, hand) order), the shards' done jobs partition the
// job list, and each job a shard ran holds exactly the grasps a single build stores for it
// (same seed), so that merging the shards (database/merge.hpp) gives the single build's content.

#include "graspdb/database/builder.hpp"

#include <gtest/gtest.h>

#include <set>

#include "builder_support.hpp"
#include "graspdb/database/compare.hpp"
#include "graspdb/database/merge.hpp"

namespace graspdb {
namespace {

using namespace graspdb::test;

class Shards : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>("shards");
    write_models(dir_->path() / "models", {2, 8});
    QuietObserver quiet;
    {
      auto store = SqliteStore::open(dir_->path() / "single.sqlite", OpenMode::create);
      build_database(fast_options(dir_->path() / "models"), store, quiet);
      single_ = std::make_unique<Content>(content_of(store));
    }
    for (int i = 1; i <= 2; ++i) {
      BuildOptions o = fast_options(dir_->path() / "models");
      o.shard = {i, 2};
      o.threads = 1;
      auto store = SqliteStore::open(shard_path(i), OpenMode::create);
      build_database(o, store, quiet);
    }
  }
  static void TearDownTestSuite() {
    single_.reset();
    dir_.reset();
  }
  static fs::path shard_path(int i) { return dir_->path() / ("shard" + std::to_string(i) + ".sqlite"); }
  static std::unique_ptr<TempDir> dir_;
  static std::unique_ptr<Content> single_;
};
std::unique_ptr<TempDir> Shards::dir_;
std::unique_ptr<Content> Shards::single_;

TEST_F(Shards, EachShardListsEveryJobAndRunsEveryNthInNameOrder) {
  // Jobs in (model, scale, hand) order: m2@1, m2@1.25, m8@1, m8@1.25 (one hand).
  const std::vector<std::string> order{"m2@1 barrett-rubber", "m2@1.25 barrett-rubber",
                                       "m8@1 barrett-rubber", "m8@1.25 barrett-rubber"};
  for (int i = 1; i <= 2; ++i) {
    const auto store = SqliteStore::open(shard_path(i), OpenMode::read_only);
    const Content c = content_of(store);
    ASSERT_EQ(c.jobs.size(), 4u);
    for (std::size_t p = 0; p < order.size(); ++p) {
      const bool mine = static_cast<int>(p % 2) == i - 1;
      EXPECT_EQ(c.jobs.at(order[p]).starts_with("done"), mine) << i << " " << order[p];
    }
    // The shared rows are the single build's.
    EXPECT_EQ(c.models, single_->models);
    EXPECT_EQ(c.scaled, single_->scaled);
    EXPECT_EQ(c.neighbours, single_->neighbours);
  }
}

TEST_F(Shards, ShardJobsHoldExactlyTheSingleBuildsGrasps) {
  std::set<std::string> done;
  for (int i = 1; i <= 2; ++i) {
    const auto store = SqliteStore::open(shard_path(i), OpenMode::read_only);
    const Content c = content_of(store);
    for (const auto& [key, job] : c.jobs) {
      if (!job.starts_with("done")) {
        EXPECT_FALSE(c.grasps.count(key)) << key;
        continue;
      }
      EXPECT_TRUE(done.insert(key).second) << key << " done in two shards";
      EXPECT_EQ(job, single_->jobs.at(key));
      EXPECT_EQ(c.grasps.at(key), single_->grasps.at(key)) << key;
    }
  }
  EXPECT_EQ(done.size(), single_->jobs.size());
}

TEST_F(Shards, MergedShardsEqualTheSingleBuild) {
  const fs::path merged = dir_->path() / "merged.sqlite";
  const std::vector<fs::path> inputs{shard_path(1), shard_path(2)};
  {
    auto out = SqliteStore::open(merged, OpenMode::create);
    merge_stores(inputs, out);
  }
  const auto out = SqliteStore::open(merged, OpenMode::read_only);
  const auto single = SqliteStore::open(dir_->path() / "single.sqlite", OpenMode::read_only);
  EXPECT_EQ(content_of(out), *single_);
  EXPECT_EQ(content_difference(read_content(out), read_content(single)), "");
  EXPECT_EQ(out.counts().jobs_pending, 0);
}

}  // namespace
}  // namespace graspdb
