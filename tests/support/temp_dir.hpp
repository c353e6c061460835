#pragma once
// A scratch directory for one test process. ctest runs every discovered test case in its own
// process, two at a time, so the directory's name carries the process id: two cases of one
// suite (each running the suite's fixture) never write into each other's files.

#include <atomic>
#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

namespace graspdb::test {

/// A fresh, empty directory `<tmp>/graspdb_<tag>_<pid>_<n>` (n counts this process's
/// directories), removed with everything in it at the end of its life.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() /
              ("graspdb_" + tag + "_" + std::to_string(::getpid()) + "_" +
               std::to_string(counter_++))) {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static inline std::atomic<int> counter_{0};
  std::filesystem::path path_;
};

}  // namespace graspdb::test
