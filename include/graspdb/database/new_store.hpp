#pragma once
/// \file
/// `create_store_file`: make a new store file whole or not at all. The store is built in a
/// temporary file beside the target (same directory, so the final rename is atomic) and
/// renamed into place only when the filling function returns; on any exception the
/// temporary file is removed and the target stays absent. A process killed midway leaves
/// at most a `<target>.partial-*` file, never a half-filled target. Import and merge into a
/// new `--db` go through it.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "graspdb/core/error.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb {

/// Whether `file` holds something a store opens or refuses (an empty regular file counts as
/// absent, as `OpenMode::create` treats it).
inline bool store_file_exists(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return false;
  return !(std::filesystem::is_regular_file(file, ec) && std::filesystem::file_size(file, ec) == 0);
}

namespace detail {

inline void remove_store_files(const std::filesystem::path& file) noexcept {
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    std::filesystem::remove(file.string() + suffix, ignored);
  }
}

}  // namespace detail

/// Creates the store `target` (absent, or an empty file) by calling `fill(store)` on a new
/// store in a temporary file beside it, then renaming that file into place. Throws `Error`
/// when `target` holds a file, when its directory is missing, or when the rename fails;
/// rethrows what `fill` throws. On any exception `target` is left as it was.
template <class Fill>
void create_store_file(const std::filesystem::path& target, Fill&& fill) {
  if (store_file_exists(target)) throw Error(target.string(), "", "already exists");
  const std::filesystem::path directory =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    throw Error(target.string(), "", "no such directory: " + directory.string());
  }
  std::filesystem::path temp;
  for (std::uint64_t n = static_cast<std::uint64_t>(
           std::chrono::steady_clock::now().time_since_epoch().count());
       ; ++n) {
    temp = target.string() + ".partial-" + std::to_string(n % 1000000007u);
    if (!std::filesystem::exists(temp, ec) && !std::filesystem::exists(temp.string() + "-wal", ec)) break;
  }
  try {
    {
      SqliteStore store = SqliteStore::open(temp, OpenMode::create);
      fill(store);
    }   // closed: SQLite checkpoints the log into the file and removes it
    if (std::filesystem::exists(temp.string() + "-wal", ec)) {
      throw Error(temp.string(), "", "the write-ahead log was not checkpointed on close");
    }
    if (store_file_exists(target)) throw Error(target.string(), "", "appeared while it was being created");
    std::filesystem::rename(temp, target, ec);
    if (ec) throw Error(target.string(), "", "cannot move the new store into place: " + ec.message());
  } catch (...) {
    detail::remove_store_files(temp);
    throw;
  }
}

}  // namespace graspdb
