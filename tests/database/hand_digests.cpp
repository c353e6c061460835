// Specification of the hand digests a database records (`hand_digest`, schema version 3): a
// build records the digest of each hand it stores jobs for, refuses to resume with another
// hand of the same name before writing anything, merges refuse two hands of one name, and
// stores older than version 3 read as they are and gain the table when opened for writing.

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "builder_support.hpp"
#include "graspdb/database/compare.hpp"
#include "graspdb/database/hand_digests.hpp"
#include "graspdb/database/merge.hpp"
#include "graspdb/database/store_check.hpp"
#include "hand/parallel_jaw.hpp"
#include "store_support.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace hand_digest_tests {

using namespace graspdb::test;

// Two versions of one test hand under one name: the parallel jaw, and the same with its pads'
// friction one ulp higher.
using JawV1 = test_hands::ParallelJaw;
struct JawV2 : test_hands::ParallelJaw {
  static std::vector<LinkSpec> links() {
    std::vector<LinkSpec> l = test_hands::ParallelJaw::links();
    for (LinkSpec& link : l) link.mu = std::bit_cast<double>(std::bit_cast<std::uint64_t>(link.mu) + 1);
    return l;
  }
};
static_assert(JawV1::name == JawV2::name);

template <class H>
HandDigestRecord digest_of() {
  const Hand<H> hand;
  return {0, hand_digest_text(hand), hand.dof};
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(HandDigests, AreRecordedAndReadBackByHand) {
  TempDir dir("hand_digests");
  SqliteStore store = SqliteStore::open(dir / "s.sqlite", OpenMode::create);
  const HandDigestRecord v1 = digest_of<JawV1>();
  const std::int64_t id = record_hand_digest(store, std::string(JawV1::name), v1);
  EXPECT_EQ(store.hand_name(id), std::string(JawV1::name));
  const HandDigestRecord expected{id, v1.digest, 1};
  EXPECT_EQ(store.hand_digest(id), expected);
  EXPECT_EQ(store.hand_digests(), std::vector<HandDigestRecord>{expected});
  EXPECT_EQ(recorded_hand_digest(store, JawV1::name), expected);
  EXPECT_FALSE(recorded_hand_digest(store, "absent-hand").has_value());
  // Recording again keeps the first digest; the store takes one row per hand.
  record_hand_digest(store, std::string(JawV1::name), digest_of<JawV2>());
  EXPECT_EQ(store.hand_digest(id), expected);
  EXPECT_THROW(store.insert_hand_digest(expected), Error);
}

TEST(HandDigests, AMalformedDigestIsRefusedNamingTheHand) {
  TempDir dir("hand_digests");
  SqliteStore store = SqliteStore::open(dir / "s.sqlite", OpenMode::create);
  const std::int64_t id = store.ensure_hand("human");
  const std::string message = error_message([&] { store.insert_hand_digest({id, "0123456789ABCDEF", 20}); });
  EXPECT_NE(message.find("hand digest of hand " + std::to_string(id)), std::string::npos) << message;
  EXPECT_NE(message.find("not 16 lowercase hex digits"), std::string::npos) << message;
  EXPECT_THROW(store.insert_hand_digest({id, "0123456789abcde", 20}), Error);
  EXPECT_THROW(store.insert_hand_digest({id, "0123456789abcdef", 0}), Error);
  EXPECT_THROW(store.insert_hand_digest({id + 1, "0123456789abcdef", 20}), Error) << "no such hand";
  EXPECT_TRUE(store.hand_digests().empty());
}

TEST(HandDigests, AChangedHandOfTheSameNameIsRefusedNamingBothDigests) {
  TempDir dir("hand_digests");
  const fs::path file = dir / "s.sqlite";
  const HandDigestRecord v1 = digest_of<JawV1>();
  const HandDigestRecord v2 = digest_of<JawV2>();
  ASSERT_NE(v1.digest, v2.digest);
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    record_hand_digest(store, std::string(JawV1::name), v1);
  }
  const std::string before = bytes_of(file);
  const SqliteStore store = SqliteStore::open(file, OpenMode::read_only);
  check_hand_digest(store, JawV1::name, v1);
  check_hand_digest(store, "another-hand", v2);
  const std::string message = error_message([&] { check_hand_digest(store, JawV2::name, v2); });
  for (const std::string& part : std::vector<std::string>{"hand 'parallel-jaw-test'", v1.digest, v2.digest,
                                                          "a new database", "the hand as it was"}) {
    EXPECT_NE(message.find(part), std::string::npos) << part << " not in: " << message;
  }
  HandDigestRecord fewer_dofs = v1;
  fewer_dofs.dofs = 2;
  EXPECT_THROW(check_hand_digest(store, JawV1::name, fewer_dofs), Error);
  EXPECT_EQ(recorded_hand_digest(store, JawV1::name)->digest, v1.digest);
  EXPECT_EQ(bytes_of(file), before);
}

TEST(HandDigests, ABuildRecordsTheDigestOfEachOfItsHands) {
  TempDir dir("hand_digests");
  write_models(dir / "models", {2});
  BuildOptions o = fast_options(dir / "models");
  o.hands = {"barrett-rubber", "human"};
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  StopAtOnce stop;
  build_database(o, store, stop);
  ASSERT_EQ(store.hand_digests().size(), 2u);
  for (const std::string& h : o.hands) {
    const auto recorded = recorded_hand_digest(store, h);
    ASSERT_TRUE(recorded.has_value()) << h;
    EXPECT_EQ(recorded->digest, with_hand(h, [](const auto& hand) { return hand_digest_text(hand); }));
    EXPECT_EQ(recorded->dofs, with_hand(h, [](const auto& hand) { return hand.dof; }));
  }
  EXPECT_TRUE(check_store(store).sound());
}

TEST(HandDigests, AResumedBuildWithAChangedHandIsRefusedBeforeAnyJobRuns) {
  TempDir dir("hand_digests");
  write_models(dir / "models", {2});
  const BuildOptions o = fast_options(dir / "models");
  const fs::path file = dir / "db.sqlite";
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    StopAtOnce stop;
    build_database(o, store, stop);
  }
  // The store now records another barrett-rubber than this graspdb's: the hand "changed".
  const std::string now = registered_hand_digest("barrett-rubber").digest;
  const std::string then = now == "0123456789abcdef" ? "fedcba9876543210" : "0123456789abcdef";
  ASSERT_EQ(execute_sql(file, "UPDATE hand_digest SET hand_digest = '" + then + "'"), "");
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::read_write);
    const StoreContent content = read_content(store);
    QuietObserver quiet;
    const std::string message = error_message([&] { build_database(o, store, quiet); });
    for (const std::string& part : std::vector<std::string>{"hand 'barrett-rubber'", then, now}) {
      EXPECT_NE(message.find(part), std::string::npos) << part << " not in: " << message;
    }
    EXPECT_EQ(store.counts().jobs_done, 0);
    EXPECT_EQ(content_difference(content, read_content(store)), "");
    EXPECT_EQ(recorded_hand_digest(store, "barrett-rubber")->digest, then);
  }
}

TEST(HandDigests, AVersionTwoStoreReadsWithoutThemAndGainsTheTableWhenOpenedForWriting) {
  TempDir dir("hand_digests");
  const fs::path file = dir / "v2.sqlite";
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    fill_store(store, 2, 2, 7);
  }
  make_version_two(file);
  const std::string before = bytes_of(file);
  {
    const SqliteStore store = SqliteStore::open(file, OpenMode::read_only);
    EXPECT_EQ(store.file_schema_version(), 2);
    EXPECT_TRUE(store.hand_digests().empty());
    EXPECT_FALSE(recorded_hand_digest(store, "human").has_value());
    const StoreCheck check = check_store(store);
    EXPECT_TRUE(check.sound()) << check.problems.front().message;
    ASSERT_EQ(check.notes.size(), 1u);
    EXPECT_NE(check.notes[0].find("no hand digests"), std::string::npos) << check.notes[0];
  }
  EXPECT_EQ(bytes_of(file), before) << "a read-only open changed a version-2 store";
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::read_write);
    EXPECT_EQ(store.file_schema_version(), SqliteStore::schema_version);
    EXPECT_TRUE(store.hand_digests().empty());
    record_hand_digest(store, "human", {0, "00000000000000aa", 4});  // fill_store's grasps: 4 DOFs
    EXPECT_EQ(store.hand_digests().size(), 1u);
    const StoreCheck check = check_store(store);
    EXPECT_TRUE(check.sound()) << check.problems.front().message;
  }
}

TEST(HandDigests, CheckFindsAMalformedDigestAndADofCountOtherThanTheGrasps) {
  TempDir dir("hand_digests");
  const fs::path file = dir / "s.sqlite";
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    fill_store(store, 1, 1, 3);  // every grasp with 4 DOF values
    store.insert_hand_digest({*store.hand_id("human"), "00000000000000aa", 4});
    store.insert_hand_digest({*store.hand_id("barrett-rubber"), "00000000000000bb", 4});
    const StoreCheck sound = check_store(store);
    EXPECT_TRUE(sound.sound()) << sound.problems.front().message;
  }
  ASSERT_EQ(execute_sql(file, "UPDATE hand_digest SET hand_digest = 'x1' WHERE hand_id = "
                              "(SELECT hand_id FROM hand WHERE hand_name = 'human'); "
                              "UPDATE hand_digest SET hand_digest_dofs = 5 WHERE hand_id = "
                              "(SELECT hand_id FROM hand WHERE hand_name = 'barrett-rubber')"),
            "");
  const SqliteStore store = SqliteStore::open(file, OpenMode::read_only);
  const StoreCheck c = check_store(store);
  ASSERT_EQ(c.problems.size(), 2u);
  std::map<std::string, const StoreProblem*> by_column;
  for (const StoreProblem& p : c.problems) {
    EXPECT_EQ(p.table, "hand_digest");
    by_column[p.column] = &p;
  }
  ASSERT_TRUE(by_column.count("hand_digest") && by_column.count("hand_digest_dofs"));
  EXPECT_EQ(by_column["hand_digest"]->row, *store.hand_id("human"));
  EXPECT_NE(by_column["hand_digest"]->message.find("not 16 lowercase hex digits"), std::string::npos);
  EXPECT_EQ(by_column["hand_digest_dofs"]->row, *store.hand_id("barrett-rubber"));
  EXPECT_NE(by_column["hand_digest_dofs"]->message.find("records 5 DOFs"), std::string::npos)
      << by_column["hand_digest_dofs"]->message;
}

// A store of `fill_store` whose hand "human" records `digest`.
void write_store_with_human(const fs::path& file, const std::string& digest) {
  SqliteStore store = SqliteStore::open(file, OpenMode::create);
  fill_store(store, 2, 2, 11);
  store.insert_hand_digest({*store.hand_id("human"), digest, 4});
}

TEST(HandDigests, MergeKeepsThemAndRefusesTwoHandsOfOneName) {
  TempDir dir("hand_digests");
  const std::string a = "00000000000000aa", b = "00000000000000bb";
  write_store_with_human(dir / "a1.sqlite", a);
  write_store_with_human(dir / "a2.sqlite", a);
  write_store_with_human(dir / "b.sqlite", b);
  {
    SqliteStore plain = SqliteStore::open(dir / "plain.sqlite", OpenMode::create);
    fill_store(plain, 2, 2, 11);
  }
  const std::array<fs::path, 3> same{dir / "a1.sqlite", dir / "a2.sqlite", dir / "plain.sqlite"};
  merge_stores(same, dir / "merged.sqlite");
  {
    const SqliteStore merged = SqliteStore::open(dir / "merged.sqlite", OpenMode::read_only);
    EXPECT_EQ(recorded_hand_digest(merged, "human"), (HandDigestRecord{*merged.hand_id("human"), a, 4}));
    EXPECT_FALSE(recorded_hand_digest(merged, "barrett-rubber").has_value());
    const SqliteStore a1 = SqliteStore::open(dir / "a1.sqlite", OpenMode::read_only);
    EXPECT_TRUE(database_content_equal(merged, a1));
    const SqliteStore plain = SqliteStore::open(dir / "plain.sqlite", OpenMode::read_only);
    EXPECT_EQ(content_difference(read_content(plain), read_content(merged)), "hand_digest human: only in the second");
  }
  const std::array<fs::path, 2> different{dir / "a1.sqlite", dir / "b.sqlite"};
  const std::string message = error_message([&] { merge_stores(different, dir / "never.sqlite"); });
  for (const std::string& part :
       std::vector<std::string>{"hand 'human'", a, b, "a1.sqlite", "b.sqlite", "conflicting hands"}) {
    EXPECT_NE(message.find(part), std::string::npos) << part << " not in: " << message;
  }
  EXPECT_FALSE(fs::exists(dir / "never.sqlite"));
}

}  // namespace hand_digest_tests
}  // namespace graspdb
