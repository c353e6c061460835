#pragma once
/// \file
/// The exclusive lock a build holds on its store for its lifetime, so that a second build
/// into the same file exits at once instead of racing the first: an OS lock (`flock`) on the
/// sidecar file `<store>.lock`, which records the holder (pid, host, start time, UTC). The
/// kernel drops the lock with the process, so a build killed by SIGKILL leaves no stale lock:
/// the file stays, unlocked, and the next build takes it. A lock file removed and recreated
/// while a process waited on the old one is detected (its inode differs) and locked afresh.

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>

#include "graspdb/core/error.hpp"

namespace graspdb::detail {

/// Holds `<store>.lock` from construction to destruction (see the file comment).
class BuildLock {
 public:
  /// Takes the lock or throws `Error(store, "", "in use by another build (pid N on HOST since
  /// TIME)")` at once; throws naming the lock file when it cannot be created.
  explicit BuildLock(const std::filesystem::path& store) : lock_file_(store.string() + ".lock") {
    for (int attempt = 0;; ++attempt) {
      fd_ = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd_ < 0) fail_system("cannot create the build lock");
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        const std::string holder = recorded_holder();
        ::close(fd_);
        fd_ = -1;
        if (error == EWOULDBLOCK) {
          throw Error(store.string(), "", "in use by another build (" + holder + ")");
        }
        errno = error;
        fail_system("cannot lock");
      }
      struct stat held {}, named {};
      if (::fstat(fd_, &held) == 0 && ::stat(lock_file_.c_str(), &named) == 0 &&
          held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
        break;
      }
      ::close(fd_);  // the file was removed (its holder finished) while we opened it
      fd_ = -1;
      if (attempt == 100) throw Error(lock_file_, "", "the build lock keeps being replaced");
    }
    const std::string holder = "pid " + std::to_string(::getpid()) + " on " + host_name() +
                               " since " + utc_now();
    if (::ftruncate(fd_, 0) != 0 ||
        ::pwrite(fd_, holder.data(), holder.size(), 0) != static_cast<ssize_t>(holder.size())) {
      fail_system("cannot record the holder of the build lock");
    }
  }
  BuildLock(const BuildLock&) = delete;
  BuildLock& operator=(const BuildLock&) = delete;
  /// Removes the lock file while still holding it, then releases the lock.
  ~BuildLock() {
    if (fd_ < 0) return;
    ::unlink(lock_file_.c_str());
    ::close(fd_);
  }

  /// The sidecar lock file.
  const std::string& file() const noexcept { return lock_file_; }

 private:
  [[noreturn]] void fail_system(const std::string& what) {
    const std::string reason = what + ": " + std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw Error(lock_file_, "", reason);
  }

  /// The holder the lock file records (read while another process holds it).
  std::string recorded_holder() const {
    char buffer[256];
    const ssize_t n = ::pread(fd_, buffer, sizeof buffer - 1, 0);
    std::string text = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text.empty() ? "holder not recorded yet; lock file " + lock_file_ : text;
  }

  static std::string host_name() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown host";
    return name;
  }

  static std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    ::gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &utc);
    return text;
  }

  std::string lock_file_;
  int fd_ = -1;
};

}  // namespace graspdb::detail
