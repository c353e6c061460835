#pragma once
/// \file
/// Whole-file reads and writes, for every reader and writer of graspdb's files (meshes, `.cla`
/// and label tables, reports): one fread into one buffer, one fwrite from one buffer, and
/// errors that name the path.

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "graspdb/core/error.hpp"

namespace graspdb {

namespace detail {

struct FileCloser {
  void operator()(std::FILE* file) const noexcept { std::fclose(file); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

inline std::string errno_message() {
  return std::generic_category().message(errno);
}

}  // namespace detail

/// The bytes of the file at `path`. Throws `Error(path, "", "cannot open: ...")` when the file
/// is missing, unreadable or a directory, and "read failed: ..." on an I/O error.
inline std::vector<char> read_file_bytes(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(name, "", "cannot open: is a directory");
  detail::FileHandle file(std::fopen(name.c_str(), "rb"));
  if (!file) throw Error(name, "", "cannot open: " + detail::errno_message());
  std::vector<char> bytes;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > 0) {
    bytes.resize(static_cast<std::size_t>(size));
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), file.get()));
  }
  // Files that grew, pipes and other files without a size are read to their end.
  char chunk[1 << 14];
  for (std::size_t got; (got = std::fread(chunk, 1, sizeof chunk, file.get())) > 0;) {
    bytes.insert(bytes.end(), chunk, chunk + got);
  }
  if (std::ferror(file.get())) throw Error(name, "", "read failed: " + detail::errno_message());
  return bytes;
}

/// Writes `bytes` to the file at `path`, replacing it. Throws `Error(path, "", ...)` when the
/// file cannot be created or written.
inline void write_file_bytes(const std::filesystem::path& path, std::string_view bytes) {
  const std::string name = path.string();
  detail::FileHandle file(std::fopen(name.c_str(), "wb"));
  if (!file) throw Error(name, "", "cannot open for writing: " + detail::errno_message());
  if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) {
    throw Error(name, "", "write failed: " + detail::errno_message());
  }
  if (std::fclose(file.release()) != 0) throw Error(name, "", "write failed: " + detail::errno_message());
}

}  // namespace graspdb
