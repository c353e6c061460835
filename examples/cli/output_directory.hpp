#pragma once
// Outputs written all at once: the files of `graspdb export-grasps` and `render` go into a new
// directory beside the output directory first and are moved into place only when every one is
// written, and a page of `graspdb view` into a file beside it, renamed when whole; so a failure
// leaves nothing half-written behind.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"

namespace graspdb::cli {

/// One output file: its name in the directory and its bytes.
using OutputFile = std::pair<std::string, std::string>;

/// Writes `files` into the directory `out` (created, or already a directory whose files of the
/// same names are replaced) through a new directory beside it, so that either every file is
/// in place or, on failure, nothing was changed. Throws `Error` naming `out`.
inline void write_output_directory(const std::string& out_text, const std::vector<OutputFile>& files) {
  namespace fs = std::filesystem;
  fs::path out = fs::path(out_text).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();
  std::error_code ec;
  const fs::file_status status = fs::status(out, ec);
  if (fs::exists(status) && !fs::is_directory(status)) throw Error(out_text, "--out", "exists and is not a directory");
  fs::path parent = out.parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec)) {
    throw Error(out_text, "--out", "cannot be created: " + parent.string() + " is not a directory");
  }
  fs::path staging;
  for (int attempt = 0;; ++attempt) {
    staging = parent / ("." + out.filename().string() + ".partial-" + std::to_string(getpid()) + "-" +
                        std::to_string(attempt));
    if (fs::create_directory(staging, ec)) break;
    if (ec) throw Error(out_text, "--out", "cannot create a directory beside it: " + ec.message());
    if (attempt == 100) throw Error(out_text, "--out", "cannot find a free name for a directory beside it");
  }
  try {
    for (const auto& [name, bytes] : files) write_file_bytes(staging / name, bytes);
    if (!fs::exists(out)) {
      fs::rename(staging, out);
      return;
    }
    for (const auto& [name, bytes] : files) fs::rename(staging / name, out / name);
    fs::remove(staging);
  } catch (const Error& e) {
    fs::remove_all(staging, ec);
    throw Error(out_text, "--out", e.reason());
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(staging, ec);
    throw Error(out_text, "--out", e.code().message());
  }
}

/// Writes `bytes` to `out` through a file beside it, renamed into place when whole. Throws
/// `Error` naming `out`.
inline void write_output_file(const std::string& out, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path path(out);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(out, "--out", "is a directory, not a page file");
  const fs::path staging = path.parent_path() / ("." + path.filename().string() + ".partial-" + std::to_string(getpid()));
  try {
    write_file_bytes(staging, bytes);
    fs::rename(staging, path);
  } catch (const Error& e) {
    fs::remove(staging, ec);
    throw Error(out, "--out", e.reason());
  } catch (const fs::filesystem_error& e) {
    fs::remove(staging, ec);
    throw Error(out, "--out", e.code().message());
  }
}

}  // namespace graspdb::cli
