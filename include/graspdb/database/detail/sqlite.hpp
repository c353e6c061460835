#pragma once
/// \file
/// A thin RAII layer over the SQLite 3 C API for the store: one connection, a cache of
/// prepared statements keyed by their SQL, a statement cursor that resets itself, and
/// SQLite's failures turned into one-line `graspdb::Error`s naming the database file (a
/// damaged file says so and names `graspdb check`).

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "graspdb/core/error.hpp"

namespace graspdb::detail {

/// `sql` on one line (runs of whitespace as one space), at most `max_bytes` bytes, for an
/// error message's context.
inline std::string sql_excerpt(std::string_view sql, std::size_t max_bytes = 80) {
  std::string out;
  for (const char c : sql) {
    const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
    if (space && (out.empty() || out.back() == ' ')) continue;
    out += space ? ' ' : c;
    if (out.size() >= max_bytes) return out + "...";
  }
  if (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

/// One SQLite connection and its prepared statements. Finalises them all before closing; a
/// connection marked `leave_rollback_journal` then switches the file from WAL to the rollback
/// journal (`journal_mode = DELETE`, which checkpoints and removes the `-wal` and `-shm`
/// files), so a finished store is readable from read-only media. The switch needs the file to
/// itself: while another connection has it open, it stays in WAL mode.
class SqliteConnection {
 public:
  SqliteConnection(std::filesystem::path path, sqlite3* db) : path_(std::move(path)), db_(db) {}
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;
  ~SqliteConnection() {
    for (auto& entry : statements_) sqlite3_finalize(entry.second);
    if (leave_rollback_journal_) {
      sqlite3_busy_timeout(db_, 0);
      sqlite3_exec(db_, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr);
    }
    sqlite3_close_v2(db_);
  }

  sqlite3* db() const noexcept { return db_; }
  const std::filesystem::path& path() const noexcept { return path_; }

  /// Whether closing switches the file to the rollback journal (writable stores).
  void leave_rollback_journal(bool on) noexcept { leave_rollback_journal_ = on; }

  /// SQLite's message for the last failure; for a damaged file, that it is damaged and how to
  /// list the damage.
  std::string reason() const {
    const int code = sqlite3_errcode(db_) & 0xff;
    std::string message = sqlite3_errmsg(db_);
    if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB) {
      message = "damaged SQLite file (" + message + "); graspdb check --db " + path_.string() +
                " lists the damage";
    }
    return message;
  }

  /// Throws `Error(path, context, reason())`.
  [[noreturn]] void fail(std::string_view context) const {
    throw Error(path_.string(), std::string(context), reason());
  }

  /// The cached prepared statement of `sql`, prepared on first use. `sql` must outlive the
  /// connection (a string literal): the cache is keyed by its address.
  sqlite3_stmt* statement(const char* sql) {
    const auto it = statements_.find(sql);
    if (it != statements_.end()) return it->second;
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v3(db_, sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt, nullptr) != SQLITE_OK) {
      fail("preparing \"" + sql_excerpt(sql) + "\"");
    }
    statements_.emplace(sql, stmt);
    return stmt;
  }

  /// Runs SQL without results (several statements allowed).
  void execute(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      sqlite3_free(message);
      fail("executing \"" + sql_excerpt(sql, 60) + "\"");
    }
  }

  /// Runs SQL, ignoring failure (rollback in destructors).
  void execute_noexcept(const char* sql) noexcept { sqlite3_exec(db_, sql, nullptr, nullptr, nullptr); }

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  std::unordered_map<const char*, sqlite3_stmt*> statements_;
  bool leave_rollback_journal_ = false;
};

/// One use of a cached statement: bind parameters (1-based, in order), step, read columns;
/// resets the statement and clears its bindings on destruction.
class SqliteQuery {
 public:
  /// `sql` must be a string literal (see `SqliteConnection::statement`).
  SqliteQuery(SqliteConnection& connection, const char* sql)
      : connection_(&connection), stmt_(connection.statement(sql)), sql_(sql) {}
  SqliteQuery(const SqliteQuery&) = delete;
  SqliteQuery& operator=(const SqliteQuery&) = delete;
  ~SqliteQuery() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

  SqliteQuery& bind(std::int64_t value) {
    check(sqlite3_bind_int64(stmt_, ++index_, value));
    return *this;
  }
  SqliteQuery& bind(double value) {
    check(sqlite3_bind_double(stmt_, ++index_, value));
    return *this;
  }
  SqliteQuery& bind(std::string_view value) {
    check(sqlite3_bind_text(stmt_, ++index_, value.data(), static_cast<int>(value.size()),
                            SQLITE_TRANSIENT));
    return *this;
  }
  SqliteQuery& bind(const std::string& value) { return bind(std::string_view(value)); }
  SqliteQuery& bind(const char* value) { return bind(std::string_view(value)); }
  SqliteQuery& bind_null() {
    check(sqlite3_bind_null(stmt_, ++index_));
    return *this;
  }

  /// Steps once: true when a row is available, false when done; throws on error.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    connection_->fail("running \"" + sql_excerpt(sql_) + "\"");
  }

  /// Steps to completion (an INSERT, UPDATE or DELETE).
  void run() {
    while (step()) {
    }
  }

  /// The storage class of a column of the current row (`SQLITE_INTEGER`, `SQLITE_FLOAT`, ...).
  int type(int column) const { return sqlite3_column_type(stmt_, column); }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(stmt_, column);
    const int n = sqlite3_column_bytes(stmt_, column);
    return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n))
             : std::string();
  }

 private:
  void check(int rc) {
    if (rc != SQLITE_OK) connection_->fail("binding a parameter of \"" + sql_excerpt(sql_) + "\"");
  }

  SqliteConnection* connection_;
  sqlite3_stmt* stmt_;
  std::string_view sql_;
  int index_ = 0;
};

/// An atomic scope: BEGIN IMMEDIATE ... COMMIT at top level, SAVEPOINT ... RELEASE inside a
/// caller's transaction; rolled back (to the savepoint) unless `commit()` ran.
class SqliteAtomic {
 public:
  explicit SqliteAtomic(SqliteConnection& connection)
      : connection_(&connection), nested_(sqlite3_get_autocommit(connection.db()) == 0) {
    connection_->execute(nested_ ? "SAVEPOINT graspdb_atomic" : "BEGIN IMMEDIATE");
  }
  SqliteAtomic(const SqliteAtomic&) = delete;
  SqliteAtomic& operator=(const SqliteAtomic&) = delete;
  ~SqliteAtomic() {
    if (done_) return;
    if (nested_) {
      connection_->execute_noexcept("ROLLBACK TO graspdb_atomic");
      connection_->execute_noexcept("RELEASE graspdb_atomic");
    } else {
      connection_->execute_noexcept("ROLLBACK");
    }
  }
  void commit() {
    connection_->execute(nested_ ? "RELEASE graspdb_atomic" : "COMMIT");
    done_ = true;
  }

 private:
  SqliteConnection* connection_;
  bool nested_;
  bool done_ = false;
};

}  // namespace graspdb::detail
