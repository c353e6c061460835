#pragma once
/// \file
/// Whole-file reads and writes, for every reader and writer of graspdb's files (meshes, `.cla`
/// and label tables, contact lists, reports): one fread into one buffer, one fwrite from one
/// buffer, and errors that name the path. Reads are bounded: a file without a size (a pipe, a
/// device) is read up to `unsized_read_limit`, and a read that runs out of memory says so with
/// the path.

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/out_of_memory.hpp"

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

/// The most bytes `read_file_bytes` reads beyond a file's size as it was when opened (256 MiB):
/// all of a file without a size (a pipe, a FIFO, a device such as `/dev/zero`), or what a
/// regular file grew by while it was read. A regular file's own size needs no limit: it is
/// known before anything is read, and memory for it is either there or refused by name.
inline constexpr std::size_t unsized_read_limit = std::size_t{256} << 20;

/// The bytes of the file at `path`. Throws `Error(path, "", ...)`: "cannot open: ..." when the
/// file is missing, unreadable or a directory; "read failed: ..." on an I/O error; "out of
/// memory reading N bytes" when its bytes do not fit in memory; and a refusal naming
/// `unsized_read_limit` when a file without a size gives more than that.
inline std::vector<char> read_file_bytes(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(name, "", "cannot open: is a directory");
  detail::FileHandle file(std::fopen(name.c_str(), "rb"));
  if (!file) throw Error(name, "", "cannot open: " + detail::errno_message());
  const bool regular = std::filesystem::is_regular_file(path, ec);
  std::uintmax_t size = regular ? std::filesystem::file_size(path, ec) : 0;
  if (ec) size = 0;
  std::vector<char> bytes = naming_out_of_memory(name, "reading " + std::to_string(size) + " bytes", [&] {
    std::vector<char> read(static_cast<std::size_t>(size));
    std::size_t used = std::fread(read.data(), 1, read.size(), file.get());
    // Whatever lies beyond the size known at opening (all of a file without one), in steps
    // that double the part read so far.
    const std::size_t known = used;
    const std::size_t limit = known + unsized_read_limit;
    int next = used == read.size() ? std::fgetc(file.get()) : EOF;
    while (next != EOF) {
      if (used == limit) {
        const std::string most = std::to_string(unsized_read_limit >> 20) + " MiB";
        throw Error(name, "",
                    regular ? "grew by more than " + most + " while it was read: refused"
                            : "is not a regular file and gives more than " + most +
                                  ", the most read from a pipe, FIFO or device: refused");
      }
      if (used == read.size()) {
        read.resize(std::min(limit, used + std::max(used - known, std::size_t{1} << 16)));
      }
      read[used++] = static_cast<char>(next);
      used += std::fread(read.data() + used, 1, read.size() - used, file.get());
      next = used == read.size() ? std::fgetc(file.get()) : EOF;
    }
    read.resize(used);
    return read;
  });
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
