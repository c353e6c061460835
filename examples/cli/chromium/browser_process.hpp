#pragma once
// A headless Chromium process for the DevTools client (chromium.hpp): started with
// `--remote-debugging-pipe`, its DevTools connection on fds 3 (it reads) and 4 (it writes),
// in a fresh temporary profile, and with its stdout and stderr in a file whose last lines
// errors can show.
//
// Chromium runs under a keeper: a forked child of the caller that starts the browser in a
// process group of its own and, as the "child subreaper" of everything below it, reaps the
// browser and every helper process (zygote, renderer, GPU) the browser leaves behind when it
// ends, so none is left a zombie or an orphan. The keeper exits when the last of them has;
// sent SIGTERM, it kills the browser's group first.
//
// fds 3 and 4 are both the child's end of one Unix stream socket pair rather than two pipes:
// Chromium only reads and writes them, and a socket lets the parent send with MSG_NOSIGNAL, so
// a browser that died makes a write fail with EPIPE instead of killing the caller by SIGPIPE.

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "../temporary_directory.hpp"
#include "graspdb/core/error.hpp"

namespace graspdb::cli::chromium {

/// The flags that make Chromium run headless and offline here: WebGL on SwiftShader (no GPU),
/// no sandbox (none is available in containers), and none of the background connections
/// (updates, sync, safe browsing) that would fail on a machine without network.
inline std::vector<std::string> headless_flags() {
  return {"--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
          "--enable-unsafe-swiftshader", "--disable-background-networking",
          "--disable-component-update", "--disable-sync", "--no-first-run",
          "--remote-debugging-pipe"};
}

/// One running Chromium and its keeper. The destructor ends them if `stop` has not (SIGTERM to
/// the keeper, which kills the browser's group; SIGKILL if it does not exit within 5 s), reaps
/// the keeper and removes the temporary directory, so no process outlives the object.
class BrowserProcess {
 public:
  /// Starts `executable` with `flags` and a new profile directory. Throws `Error` naming the
  /// executable when it cannot be started.
  BrowserProcess(const std::string& executable, const std::vector<std::string>& flags)
      : executable_(executable), directory_("graspdb-chromium-", "Chromium's profile") {
    try {
      start(flags);
    } catch (...) {
      close_fd(socket_);
      throw;
    }
  }

  /// Stops the browser; the temporary directory goes after it, with the members.
  ~BrowserProcess() {
    stop(std::chrono::milliseconds(0));
    close_fd(socket_);
  }

  BrowserProcess(const BrowserProcess&) = delete;
  BrowserProcess& operator=(const BrowserProcess&) = delete;

  /// The parent's end of the DevTools connection.
  int socket() const { return socket_; }
  const std::string& executable() const { return executable_; }

  /// Waits up to `grace` for the browser and its helpers to exit by themselves, then kills
  /// them; reaps the keeper either way. Does nothing once the keeper has been reaped.
  void stop(std::chrono::milliseconds grace) noexcept {
    if (keeper_ <= 0) return;
    if (!wait_for_keeper(grace)) {
      ::kill(keeper_, SIGTERM);
      if (!wait_for_keeper(std::chrono::seconds(5))) {
        ::kill(keeper_, SIGKILL);
        while (::waitpid(keeper_, &status_, 0) < 0 && errno == EINTR) {
        }
        keeper_ = -1;
      }
    }
  }

  /// Whether the browser and its helpers have all exited (the keeper is reaped then).
  bool reaped() noexcept {
    if (keeper_ <= 0) return true;
    if (::waitpid(keeper_, &status_, WNOHANG) != keeper_) return false;
    keeper_ = -1;
    return true;
  }

  /// How the browser ended ("exited with status 1", "was killed by signal 11"), or "is running".
  std::string exit_description() const {
    if (keeper_ > 0) return "is running";
    if (!WIFEXITED(status_)) return "was killed by signal " + std::to_string(WTERMSIG(status_));
    const int code = WEXITSTATUS(status_);
    if (code > 128) return "was killed by signal " + std::to_string(code - 128);
    return "exited with status " + std::to_string(code);
  }

  /// The last `count` lines Chromium wrote to stderr, joined by " | ", leaving out the D-Bus
  /// complaints it always makes where no session bus runs.
  std::string stderr_tail(std::size_t count = 6) const {
    std::ifstream in(directory_.path() / "stderr.txt");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
      if (line.find("dbus") == std::string::npos && !line.empty()) lines.push_back(line);
    }
    std::string tail;
    for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i) {
      if (!tail.empty()) tail += " | ";
      tail += lines[i];
    }
    return tail.empty() ? "(nothing on stderr)" : tail;
  }

 private:
  void start(const std::vector<std::string>& flags) {
    std::vector<std::string> words{executable_};
    words.insert(words.end(), flags.begin(), flags.end());
    words.push_back("--user-data-dir=" + (directory_.path() / "profile").string());
    words.push_back("about:blank");
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);

    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) fail("cannot create a socket pair");
    socket_ = pair[0];
    Fd child_end{pair[1]};
    Fd output{::open((directory_.path() / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600)};
    Fd null_input{::open("/dev/null", O_RDONLY | O_CLOEXEC)};
    int exec_status[2];  // the browser's errno when exec fails; closed by a successful exec
    if (output.fd < 0 || null_input.fd < 0 || ::pipe2(exec_status, O_CLOEXEC) != 0) {
      fail("cannot prepare Chromium's standard streams");
    }
    Fd status_read{exec_status[0]};
    Fd status_write{exec_status[1]};

    const pid_t pid = ::fork();
    if (pid < 0) fail("cannot fork");
    if (pid == 0) keep(argv.data(), child_end.fd, output.fd, null_input.fd, status_write.fd);
    keeper_ = pid;
    status_write.reset();
    int child_errno = 0;
    ssize_t got = 0;
    while ((got = ::read(status_read.fd, &child_errno, sizeof child_errno)) < 0 && errno == EINTR) {
    }
    if (got == static_cast<ssize_t>(sizeof child_errno)) {
      stop(std::chrono::milliseconds(1000));
      throw Error(executable_, "", std::string("cannot start Chromium: ") + std::strerror(child_errno));
    }
  }

  /// The group of the browser the keeper started, for its SIGTERM handler.
  static inline volatile sig_atomic_t browser_group_ = 0;

  /// The keeper (in the forked child; async-signal-safe calls only): starts the browser,
  /// closes every fd, reaps until no descendant is left, and exits with the browser's status
  /// (128 + the signal when it was killed).
  [[noreturn]] static void keep(char** argv, int socket, int output, int input, int status) {
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    sigset_t terminate;
    sigemptyset(&terminate);
    sigaddset(&terminate, SIGTERM);
    ::sigprocmask(SIG_BLOCK, &terminate, nullptr);
    struct sigaction on_terminate {};
    on_terminate.sa_handler = [](int) {
      if (browser_group_ > 0) ::kill(-browser_group_, SIGKILL);
    };
    ::sigaction(SIGTERM, &on_terminate, nullptr);
    const pid_t browser = ::fork();
    if (browser == 0) exec_browser(argv, socket, output, input, status);
    ::close_range(3, ~0U, 0);
    if (browser < 0) ::_exit(127);
    ::setpgid(browser, browser);  // also done by the browser: whichever runs first
    browser_group_ = browser;
    ::sigprocmask(SIG_UNBLOCK, &terminate, nullptr);
    int browser_status = 0;
    while (true) {
      int reaped = 0;
      const pid_t child = ::waitpid(-1, &reaped, 0);
      if (child == browser) browser_status = reaped;
      if (child < 0 && errno != EINTR) break;
    }
    ::_exit(WIFEXITED(browser_status) ? WEXITSTATUS(browser_status) : 128 + WTERMSIG(browser_status));
  }

  /// The browser (in the keeper's forked child): every fd it needs is first moved above the
  /// ones it is given, so dup2 onto 0 to 4 overwrites none of them; the caller's other fds are
  /// close-on-exec.
  [[noreturn]] static void exec_browser(char** argv, int socket, int output, int input, int status) {
    ::setpgid(0, 0);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int high_socket = ::fcntl(socket, F_DUPFD_CLOEXEC, 10);
    const int high_output = ::fcntl(output, F_DUPFD_CLOEXEC, 10);
    const int high_input = ::fcntl(input, F_DUPFD_CLOEXEC, 10);
    if (high_socket >= 0 && high_output >= 0 && high_input >= 0 && ::dup2(high_input, 0) == 0 &&
        ::dup2(high_output, 1) == 1 && ::dup2(high_output, 2) == 2 && ::dup2(high_socket, 3) == 3 &&
        ::dup2(high_socket, 4) == 4) {
      ::execv(argv[0], argv);
    }
    const int error = errno;
    [[maybe_unused]] const ssize_t ignored = ::write(status, &error, sizeof error);
    ::_exit(127);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(executable_, "", what + ": " + std::strerror(errno));
  }

  static void close_fd(int& fd) noexcept {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }

  bool wait_for_keeper(std::chrono::milliseconds limit) noexcept {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (!reaped()) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  }

  /// An fd closed at the end of its scope.
  struct Fd {
    int fd = -1;
    ~Fd() { reset(); }
    void reset() noexcept { close_fd(fd); }
  };

  std::string executable_;
  TemporaryDirectory directory_;
  int socket_ = -1;
  pid_t keeper_ = -1;
  int status_ = 0;
};

}  // namespace graspdb::cli::chromium
