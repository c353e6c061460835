// Specification of merge_stores and the content comparison: shard stores merged equal one
// store with every row (up to ids), conflicting rows are refused with nothing written, and
// merging again changes nothing.

#include "graspdb/database/merge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "graspdb/database/cgdb_text.hpp"
#include "graspdb/database/compare.hpp"
#include "store_support.hpp"

namespace graspdb {
namespace {

using test::TempDir;

// A deterministic "build" over 3 models x 2 scales x 2 hands: every row is a function of
// names only. Only jobs with index % shards == shard - 1 are completed (shard 0: all);
// `reverse` inserts the models in the opposite order, so the ids differ between stores.
void build(SqliteStore& store, int shard, int shards, bool reverse = false) {
  std::vector<std::string> names{"m1", "m2", "m3"};
  if (reverse) std::reverse(names.begin(), names.end());
  store.set_meta("model_root", "/models");
  const auto source = store.ensure_grasp_source("EIGENGRASPS", "planner");
  const auto zernike = store.ensure_distance_function("ZERNIKE", "L2");
  std::vector<std::pair<std::string, std::int64_t>> jobs;
  for (const std::string& hand : {std::string("human"), std::string("barrett-rubber")}) store.ensure_hand(hand);
  for (const std::string& name : names) {
    std::uint64_t state = std::hash<std::string>{}(name) & 0xFFFF;
    const auto id = store.insert_original_model(test::random_model(state, name, {"mug"}));
    for (double scale : {0.75, 1.5}) {
      const auto sid = store.insert_scaled_model({0, id, name + "_" + test::numbered("", static_cast<long long>(scale * 100)), scale, 0.05 * scale});
      for (const std::string hand : {"barrett-rubber", "human"}) {
        const auto jid = store.insert_job({0, sid, *store.hand_id(hand), JobStatus::pending, state, 0, 0, 0});
        jobs.emplace_back(name + "/" + test::numbered("", static_cast<long long>(scale * 100)) + "/" + hand, jid);
      }
    }
  }
  std::sort(jobs.begin(), jobs.end());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (shard != 0 && static_cast<int>(i % static_cast<std::size_t>(shards)) != shard - 1) continue;
    std::uint64_t state = std::hash<std::string>{}(jobs[i].first);
    const std::string hand = jobs[i].first.substr(jobs[i].first.rfind('/') + 1);
    std::vector<GraspRecord> grasps;
    for (int g = 0; g < 3; ++g) grasps.push_back({0, 0, 0, source, test::random_grasp(state, hand, 3)});
    store.complete_job(jobs[i].second, 1.0 + static_cast<double>(i), 100, grasps);
  }
  // Neighbours need all models: add them after.
  for (const std::string& name : names) {
    std::vector<NeighbourRecord> ns;
    for (const std::string& other : names) {
      if (other != name) ns.push_back({0, 0, store.original_model(other)->id, 0, name < other ? 1.0 : 2.0});
    }
    store.replace_neighbours(store.original_model(name)->id, zernike, ns);
  }
}

TEST(Merge, ShardsMergedEqualOneStoreWithAllRows) {
  TempDir dir("merge");
  SqliteStore whole = SqliteStore::open(dir / "whole.sqlite", OpenMode::create);
  build(whole, 0, 1);
  {
    SqliteStore a = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
    build(a, 1, 2);
    SqliteStore b = SqliteStore::open(dir / "b.sqlite", OpenMode::create);
    build(b, 2, 2, true);
    EXPECT_FALSE(database_content_equal(a, whole));
    EXPECT_EQ(a.counts().jobs_pending, 6);
  }
  SqliteStore merged = SqliteStore::open(dir / "merged.sqlite", OpenMode::create);
  const std::vector<std::filesystem::path> inputs{dir / "a.sqlite", dir / "b.sqlite"};
  const MergeReport report = merge_stores(inputs, merged);
  EXPECT_EQ(report.inputs, 2u);
  EXPECT_EQ(report.counts.jobs_done, 12);
  EXPECT_EQ(report.counts.jobs_pending, 0);
  EXPECT_EQ(report.counts.grasps, 36);
  const std::string difference = content_difference(read_content(merged), read_content(whole));
  EXPECT_TRUE(difference.empty()) << difference;
  // Ids are renumbered by names: the first model is m1 whatever the inputs' order.
  EXPECT_EQ(merged.original_models().front().name, "m1");
  EXPECT_EQ(merged.original_models().front().id, 1);
}

TEST(Merge, MergingAgainIsIdempotent) {
  TempDir dir("merge");
  {
    SqliteStore a = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
    build(a, 1, 2);
    SqliteStore b = SqliteStore::open(dir / "b.sqlite", OpenMode::create);
    build(b, 2, 2);
  }
  SqliteStore merged = SqliteStore::open(dir / "merged.sqlite", OpenMode::create);
  const std::vector<std::filesystem::path> inputs{dir / "a.sqlite", dir / "b.sqlite"};
  merge_stores(inputs, merged);
  const StoreContent once = read_content(merged);
  const auto ids_once = merged.all_grasps();
  merge_stores(inputs, merged);
  const std::vector<std::filesystem::path> one{dir / "a.sqlite"};
  merge_stores(one, merged);
  EXPECT_TRUE(content_difference(read_content(merged), once, {true, {}}).empty());
  EXPECT_TRUE(merged.all_grasps() == ids_once);   // same ids too
}

TEST(Merge, ConflictingRowsAreRefusedNamingBothFilesAndNothingIsWritten) {
  TempDir dir("merge");
  {
    SqliteStore a = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
    build(a, 1, 2);
    SqliteStore b = SqliteStore::open(dir / "b.sqlite", OpenMode::create);
    build(b, 2, 2);
    SqliteStore c = SqliteStore::open(dir / "c.sqlite", OpenMode::create);
    build(c, 1, 2);
    // The same model with another rescale.
    c.connection().execute("UPDATE original_model SET original_model_grasping_rescale = 2 WHERE original_model_name = 'm2'");
    SqliteStore d = SqliteStore::open(dir / "d.sqlite", OpenMode::create);
    build(d, 1, 2);
    // A job done in both with other grasps.
    d.connection().execute("UPDATE grasp SET grasp_epsilon_quality = 0.5 WHERE grasp_id = 1");
  }
  SqliteStore merged = SqliteStore::open(dir / "merged.sqlite", OpenMode::create);
  const std::vector<std::filesystem::path> good{dir / "b.sqlite"};
  merge_stores(good, merged);
  const StoreContent before = read_content(merged);
  for (const char* bad : {"c.sqlite", "d.sqlite"}) {
    const std::vector<std::filesystem::path> inputs{dir / "a.sqlite", dir / bad};
    try {
      merge_stores(inputs, merged);
      ADD_FAILURE() << bad << " merged";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("conflicting rows"), std::string::npos) << what;
      EXPECT_NE(what.find((dir / bad).string()), std::string::npos) << what;
      // ... and the file the row came from first (the output's own rows come first).
      EXPECT_TRUE(what.find("in " + (dir / "a.sqlite").string()) != std::string::npos ||
                  what.find("in " + (dir / "merged.sqlite").string()) != std::string::npos)
          << what;
    }
    EXPECT_TRUE(content_difference(read_content(merged), before, {true, {}}).empty());
  }
}

// The CGDB text of the store file `file`, every table concatenated.
std::string merged_texts(const std::filesystem::path& file) {
  std::string all;
  for (const CgdbTextFile& f : format_cgdb_text(SqliteStore::open(file, OpenMode::read_only))) {
    all += f.source + "\n" + f.content;
  }
  return all;
}

TEST(Merge, InputsInAnyOrderGiveByteIdenticalExports) {
  TempDir dir("merge");
  {
    SqliteStore a = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
    build(a, 1, 2);
    a.ensure_distance_function("PSB", "same class");
    a.ensure_alignment_method("PCA");
    SqliteStore b = SqliteStore::open(dir / "b.sqlite", OpenMode::create);
    build(b, 2, 2, true);
    b.ensure_alignment_method("ICP");
    b.ensure_grasp_source("HUMAN", "by hand");
    // c: shard 1 again, its jobs done in other wall times (longer for one, shorter for another).
    SqliteStore c = SqliteStore::open(dir / "c.sqlite", OpenMode::create);
    build(c, 1, 2);
    c.connection().execute("UPDATE build_job SET build_job_seconds = build_job_seconds + 5 WHERE build_job_status = 'done'");
    c.connection().execute("UPDATE build_job SET build_job_seconds = 0.25 WHERE build_job_id = (SELECT max(build_job_id) FROM build_job WHERE build_job_status = 'done')");
  }
  const std::vector<std::vector<std::string>> orders{{"a", "b", "c"}, {"c", "b", "a"}, {"b", "a", "c"}, {"c", "a", "b"}};
  std::vector<std::string> exports;
  for (std::size_t i = 0; i < orders.size(); ++i) {
    std::vector<std::filesystem::path> inputs;
    for (const std::string& name : orders[i]) inputs.push_back(dir / (name + ".sqlite"));
    const std::filesystem::path out = dir / test::numbered("merged", static_cast<long long>(i));
    merge_stores(inputs, out);
    exports.push_back(merged_texts(out));
    EXPECT_EQ(exports[i], exports[0]) << "inputs in order " << i;
  }
  // Lookup ids by name: PSB before ZERNIKE, ICP before PCA, EIGENGRASPS before HUMAN.
  const SqliteStore merged = SqliteStore::open(dir / "merged0", OpenMode::read_only);
  EXPECT_EQ(merged.distance_functions().front().name, "PSB");
  EXPECT_EQ(merged.alignment_methods().front().name, "ICP");
  EXPECT_EQ(merged.grasp_sources().front().name, "EIGENGRASPS");
  EXPECT_EQ(merged.hands().front().name, "barrett-rubber");
  // Of a job done in a and in c, the shorter wall time.
  const SqliteStore a = SqliteStore::open(dir / "a.sqlite", OpenMode::read_only);
  const StoreContent in_a = read_content(a), in_merged = read_content(merged);
  int shorter_in_c = 0;
  for (const auto& [key, job] : in_a.jobs) {
    if (job.status != JobStatus::done) continue;
    const double kept = in_merged.jobs.at(key).seconds;
    EXPECT_TRUE(kept == job.seconds || kept == 0.25) << detail::key_text(key);
    shorter_in_c += kept == 0.25;
  }
  EXPECT_EQ(shorter_in_c, 1);
}

TEST(Merge, AStoreIsNotMergedIntoItself) {
  TempDir dir("merge");
  SqliteStore a = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
  build(a, 1, 2, true);
  a.ensure_distance_function("PSB", "same class");   // id 2: renumbering by name would make it 1
  const auto functions = a.distance_functions();
  const auto grasps = a.all_grasps();
  std::filesystem::create_directories(dir / "sub");
  for (const std::filesystem::path& spelling :
       {dir / "a.sqlite", dir / "sub/../a.sqlite", std::filesystem::relative(dir / "a.sqlite")}) {
    const std::vector<std::filesystem::path> inputs{dir / "b-missing.sqlite", spelling};
    try {
      merge_stores(inputs, a);
      ADD_FAILURE() << "merged " << spelling << " into itself";
    } catch (const Error& e) {
      EXPECT_EQ(e.input(), spelling.string());
      EXPECT_NE(e.reason().find("not merged into itself"), std::string::npos) << e.what();
    }
  }
  const std::vector<std::filesystem::path> self{dir / "a.sqlite"};
  EXPECT_THROW(merge_stores(self, dir / "a.sqlite"), Error);
  EXPECT_EQ(a.distance_functions(), functions);
  EXPECT_TRUE(a.all_grasps() == grasps);
}

TEST(Merge, AFailedMergeLeavesItsTargetAsItWas) {
  TempDir dir("merge");
  {
    SqliteStore a = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
    build(a, 1, 2);
    SqliteStore c = SqliteStore::open(dir / "c.sqlite", OpenMode::create);
    build(c, 1, 2);
    c.connection().execute("UPDATE original_model SET original_model_grasping_rescale = 2 WHERE original_model_name = 'm2'");
  }
  std::ofstream(dir / "text.sqlite") << "not a store";
  const std::filesystem::path target = dir / "new.sqlite";
  for (const char* bad : {"c.sqlite", "text.sqlite", "missing.sqlite"}) {
    const std::vector<std::filesystem::path> inputs{dir / "a.sqlite", dir / bad};
    EXPECT_THROW(merge_stores(inputs, target), Error) << bad;
    EXPECT_FALSE(std::filesystem::exists(target)) << bad;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find("partial"), std::string::npos) << entry.path();
  }
  // A good merge into the same path creates it.
  const std::vector<std::filesystem::path> good{dir / "a.sqlite"};
  EXPECT_EQ(merge_stores(good, target).counts.grasps, 18);
  EXPECT_TRUE(database_content_equal(SqliteStore::open(target, OpenMode::read_only),
                                     SqliteStore::open(dir / "a.sqlite", OpenMode::read_only)));
}

TEST(Compare, FindsTheFirstDifferenceByNames) {
  TempDir dir("merge");
  SqliteStore a = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
  build(a, 0, 1);
  SqliteStore b = SqliteStore::open(dir / "b.sqlite", OpenMode::create);
  build(b, 0, 1, true);
  EXPECT_TRUE(database_content_equal(a, b));   // other ids, same content
  b.connection().execute("UPDATE grasp SET grasp_energy = grasp_energy + 1 WHERE grasp_id = 5");
  EXPECT_NE(content_difference(read_content(a), read_content(b)).find("grasp "), std::string::npos);
  EXPECT_FALSE(database_content_equal(a, b));
  a.set_meta("x", "1");
  CompareOptions options;
  options.ignore_meta = {"x"};
  EXPECT_NE(content_difference(read_content(a), read_content(a), options), "x");
}

}  // namespace
}  // namespace graspdb
