#pragma once
// A directory of one's own under the system's temporary directory, removed with everything in
// it when its owner goes: Chromium's profile and streams (chromium/browser_process.hpp) and the
// page `graspdb render` opens (render_pictures.hpp).

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "graspdb/core/error.hpp"

namespace graspdb::cli {

class TemporaryDirectory {
 public:
  /// Creates `<temporary directory>/<prefix>` plus six random characters (mkdtemp). Throws
  /// `Error` naming the path and `purpose` when it cannot.
  TemporaryDirectory(const std::string& prefix, const std::string& purpose) {
    std::string name = (std::filesystem::temp_directory_path() / prefix).string() + std::string(6, 'X');
    if (!::mkdtemp(name.data())) {
      throw Error(name, "", "cannot create a temporary directory for " + purpose + ": " + std::strerror(errno));
    }
    path_ = name;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace graspdb::cli
