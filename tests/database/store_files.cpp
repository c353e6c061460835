// Specification of what SqliteStore::open accepts: its own stores, created on demand, and
// nothing else. Every other file is refused with an Error naming the file and the reason,
// and is left byte-for-byte unchanged.

#include <gtest/gtest.h>

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/database/sqlite_store.hpp"
#include "store_support.hpp"

namespace graspdb {
namespace {

using test::TempDir;

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// Opens `file` in `mode`, expects an Error naming the file whose reason contains `reason`,
// and checks the file is unchanged.
void expect_refused(const std::filesystem::path& file, OpenMode mode, const std::string& reason) {
  const bool existed = std::filesystem::exists(file);
  const bool regular = std::filesystem::is_regular_file(file);
  const std::string before = regular ? bytes_of(file) : "";
  try {
    SqliteStore::open(file, mode);
    ADD_FAILURE() << file << " was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), file.string());
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::exists(file), existed);
  if (regular) {
    EXPECT_EQ(bytes_of(file), before) << "the refused file was modified";
  }
}

// Runs SQL on a plain SQLite connection (to make foreign and tampered files).
void raw_sql(const std::filesystem::path& file, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.string().c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
}

std::filesystem::path real_store(const TempDir& dir) {
  const auto file = dir / "real.sqlite";
  SqliteStore store = SqliteStore::open(file, OpenMode::create);
  test::fill_store(store, 4, 5, 11);
  return file;
}

TEST(StoreFiles, CreateMakesAStoreThatReopensInEveryMode) {
  TempDir dir("files");
  const auto file = dir / "new.sqlite";
  { SqliteStore::open(file, OpenMode::create).ensure_hand("human"); }
  EXPECT_EQ(SqliteStore::open(file, OpenMode::read_only).hands().size(), 1u);
  EXPECT_EQ(SqliteStore::open(file, OpenMode::read_write).hands().size(), 1u);
  EXPECT_EQ(SqliteStore::open(file, OpenMode::create).hands().size(), 1u);
  EXPECT_EQ(SqliteStore::open(file, OpenMode::read_only).path(), file);
}

TEST(StoreFiles, AMissingFileIsRefusedUnlessCreating) {
  TempDir dir("files");
  expect_refused(dir / "missing.sqlite", OpenMode::read_only, "no such file");
  expect_refused(dir / "missing.sqlite", OpenMode::read_write, "no such file");
  expect_refused(dir.path(), OpenMode::read_only, "directory");
}

TEST(StoreFiles, BytesThatAreNotSqliteAreRefused) {
  TempDir dir("files");
  const auto text = dir / "model.off";
  write_bytes(text, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + std::string(200, ' '));
  for (OpenMode mode : {OpenMode::read_only, OpenMode::read_write, OpenMode::create}) {
    expect_refused(text, mode, "not an SQLite database");
  }
  const auto empty = dir / "empty.sqlite";
  write_bytes(empty, "");
  expect_refused(empty, OpenMode::read_only, "empty file");
}

TEST(StoreFiles, ATruncatedCopyOfARealStoreIsRefused) {
  TempDir dir("files");
  const std::string bytes = bytes_of(real_store(dir));
  ASSERT_GT(bytes.size(), 8192u);
  for (std::size_t keep : {std::size_t{50}, std::size_t{4096}, bytes.size() / 2, bytes.size() - 100}) {
    const auto cut = dir / test::numbered("cut", static_cast<long long>(keep));
    write_bytes(cut, bytes.substr(0, keep));
    expect_refused(cut, OpenMode::read_only, keep < 100 ? "not an SQLite" : "truncated");
    expect_refused(cut, OpenMode::read_write, keep < 100 ? "not an SQLite" : "truncated");
  }
}

TEST(StoreFiles, ACorruptStoreIsRefusedOrFailsWithAnErrorNeverACrash) {
  TempDir dir("files");
  std::string bytes = bytes_of(real_store(dir));
  // Scribble over the schema page (page 1 after the 100-byte header).
  for (std::size_t i = 100; i < 4096 && i < bytes.size(); ++i) bytes[i] = static_cast<char>(0xA5 ^ i);
  const auto bad = dir / "scribbled.sqlite";
  write_bytes(bad, bytes);
  expect_refused(bad, OpenMode::read_only, "corrupt");
}

TEST(StoreFiles, AnSqliteDatabaseOfAnotherApplicationIsRefused) {
  TempDir dir("files");
  const auto other = dir / "other.sqlite";
  raw_sql(other, "CREATE TABLE people (name TEXT); INSERT INTO people VALUES ('ada');");
  for (OpenMode mode : {OpenMode::read_only, OpenMode::read_write, OpenMode::create}) {
    expect_refused(other, mode, "not a graspdb store");
  }
  // An SQLite file with the CGDB's table names but not written by graspdb is foreign too.
  const auto lookalike = dir / "lookalike.sqlite";
  raw_sql(lookalike, "CREATE TABLE grasp (grasp_id INTEGER PRIMARY KEY);");
  expect_refused(lookalike, OpenMode::read_write, "not a graspdb store");
  // An empty SQLite database is refused unless creating.
  const auto blank = dir / "blank.sqlite";
  raw_sql(blank, "PRAGMA page_size = 4096; VACUUM;");
  if (std::filesystem::file_size(blank) > 0) {
    expect_refused(blank, OpenMode::read_only, "empty SQLite database");
  }
}

TEST(StoreFiles, AStoreOfAnotherSchemaVersionIsRefused) {
  TempDir dir("files");
  const auto file = real_store(dir);
  raw_sql(file, "PRAGMA user_version = 99;");
  for (OpenMode mode : {OpenMode::read_only, OpenMode::read_write, OpenMode::create}) {
    expect_refused(file, mode, "schema version 99; this graspdb reads versions 1 to " +
                                   std::to_string(SqliteStore::schema_version));
  }
}

TEST(StoreFiles, AStoreMissingATableOrItsMetaVersionIsRefused) {
  TempDir dir("files");
  const auto file = real_store(dir);
  const auto copy = dir / "copy.sqlite";
  std::filesystem::copy_file(file, copy);
  const auto no_digests = dir / "no_digests.sqlite";
  std::filesystem::copy_file(file, no_digests);
  raw_sql(file, "DELETE FROM graspdb_meta WHERE graspdb_meta_key = 'schema_version';");
  expect_refused(file, OpenMode::read_only, "schema_version");
  raw_sql(copy, "PRAGMA foreign_keys = OFF; DROP TABLE alignment;");
  expect_refused(copy, OpenMode::read_only, "alignment");
  raw_sql(no_digests, "DROP TABLE hand_digest;");
  expect_refused(no_digests, OpenMode::read_only, "without its table 'hand_digest' (damaged)");
}

TEST(StoreFiles, AStoreWithoutOneOfItsTriggersIsRefused) {
  TempDir dir("files");
  const auto file = real_store(dir);
  raw_sql(file, "DROP TRIGGER grasp_beyond_its_job;");
  expect_refused(file, OpenMode::read_only, "without its trigger 'grasp_beyond_its_job' (damaged)");
}

/// The files in `dir` by name.
std::vector<std::string> listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// Bytes 18 and 19 of the SQLite header: 1 1 in rollback-journal mode, 2 2 in WAL mode.
std::pair<int, int> journal_versions(const std::filesystem::path& file) {
  const std::string bytes = bytes_of(file);
  return {static_cast<unsigned char>(bytes.at(18)), static_cast<unsigned char>(bytes.at(19))};
}

TEST(StoreFiles, AClosedWriterLeavesTheFileInRollbackModeWithNothingBesideIt) {
  TempDir dir("files");
  const auto file = real_store(dir);
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"real.sqlite"});
  EXPECT_EQ(journal_versions(file), std::make_pair(1, 1));
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::read_write);
    EXPECT_EQ(journal_versions(file), std::make_pair(2, 2)) << "a writer runs in WAL mode";
    store.ensure_hand("barrett-metal");
  }
  EXPECT_EQ(journal_versions(file), std::make_pair(1, 1));
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"real.sqlite"});
  EXPECT_TRUE(SqliteStore::open(file, OpenMode::read_only).hand_id("barrett-metal").has_value());
}

TEST(StoreFiles, AReadOnlyOpenWritesNothing) {
  TempDir dir("files");
  const auto file = real_store(dir);
  const std::string before = bytes_of(file);
  {
    const SqliteStore store = SqliteStore::open(file, OpenMode::read_only);
    EXPECT_EQ(store.all_grasps().size(), 4u * 2 * 2 * 5);
    EXPECT_TRUE(store.damage().empty());
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"real.sqlite"});
  }
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"real.sqlite"});
  EXPECT_EQ(bytes_of(file), before);
}

/// In a child process without write permission (root drops to nobody, for whom permissions
/// apply), opens `file` read-only and counts its grasps; the child's exit status: 0 when
/// `grasps` were read, 1 on a wrong count, 2 on an error, 77 when it cannot drop root.
int grasps_read_without_write_access(const std::filesystem::path& file, std::size_t grasps) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(77);
    try {
      const SqliteStore store = SqliteStore::open(file, OpenMode::read_only);
      _exit(store.all_grasps().size() == grasps ? 0 : 1);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      _exit(2);
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(StoreFiles, AStoreReadsFromAReadOnlyDirectoryInRollbackOrWalMode) {
  TempDir dir("files");
  const auto media = dir / "media";
  std::filesystem::create_directories(media);
  const auto rollback = media / "rollback.sqlite";
  const auto wal = media / "wal.sqlite";
  {
    SqliteStore store = SqliteStore::open(rollback, OpenMode::create);
    test::fill_store(store, 2, 3, 12);
  }
  std::filesystem::copy_file(rollback, wal);
  // An older graspdb (or a killed build, checkpointed since) left the file in WAL mode.
  raw_sql(wal, "PRAGMA journal_mode = WAL;");
  ASSERT_EQ(journal_versions(wal), std::make_pair(2, 2));
  ASSERT_EQ(listing(media), (std::vector<std::string>{"rollback.sqlite", "wal.sqlite"}));
  using std::filesystem::perms;
  std::filesystem::permissions(dir.path(), perms::owner_all | perms::group_read | perms::group_exec |
                                               perms::others_read | perms::others_exec);
  for (const auto& f : {rollback, wal}) {
    std::filesystem::permissions(f, perms::owner_read | perms::group_read | perms::others_read);
  }
  std::filesystem::permissions(media, perms::owner_read | perms::owner_exec | perms::group_read |
                                          perms::group_exec | perms::others_read | perms::others_exec);
  const int from_rollback = grasps_read_without_write_access(rollback, 2u * 2 * 2 * 3);
  const int from_wal = grasps_read_without_write_access(wal, 2u * 2 * 2 * 3);
  std::filesystem::permissions(media, perms::owner_all);
  if (from_rollback == 77) GTEST_SKIP() << "cannot drop root to test without write access";
  EXPECT_EQ(from_rollback, 0);
  EXPECT_EQ(from_wal, 0);
  EXPECT_EQ(listing(media), (std::vector<std::string>{"rollback.sqlite", "wal.sqlite"}));
}

}  // namespace
}  // namespace graspdb
