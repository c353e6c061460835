#pragma once
// The framing of Chromium's `--remote-debugging-pipe`: each message, either way, is one JSON
// object followed by a NUL byte. Sends whole messages and receives them one at a time, each
// wait bounded by a deadline.

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <string_view>

#include "../json_reader.hpp"
#include "graspdb/core/error.hpp"

namespace graspdb::cli::chromium {

/// What `DevToolsConnection::receive` found before its deadline.
struct Incoming {
  enum class Kind { message, timeout, closed };
  Kind kind = Kind::timeout;
  JsonValue message;
};

/// The parent's end of a DevTools connection (the fd is borrowed, not closed here).
class DevToolsConnection {
 public:
  explicit DevToolsConnection(int fd) : fd_(fd) {}

  /// Sends one message (a JSON object). Returns false when the browser has closed its end.
  bool send(std::string_view message) {
    std::string framed(message);
    framed += '\0';
    std::size_t sent = 0;
    while (sent < framed.size()) {
      const ssize_t n = ::send(fd_, framed.data() + sent, framed.size() - sent, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      sent += static_cast<std::size_t>(n);
    }
    return true;
  }

  /// The next message, waiting until `deadline` at most. A message that is not JSON is an
  /// `Error` (Chromium only sends JSON, so it means the connection is not what it should be).
  Incoming receive(std::chrono::steady_clock::time_point deadline) {
    while (true) {
      const auto end = std::find(buffer_.begin() + static_cast<std::ptrdiff_t>(scanned_), buffer_.end(), '\0');
      if (end != buffer_.end()) {
        const auto length = static_cast<std::size_t>(end - buffer_.begin());
        Incoming incoming{Incoming::Kind::message,
                          parse_json(std::string_view(buffer_.data(), length), "Chromium's DevTools message",
                                     JsonLimits{64, std::size_t{512} << 20})};
        buffer_.erase(0, length + 1);
        scanned_ = 0;
        return incoming;
      }
      scanned_ = buffer_.size();
      if (closed_) return {Incoming::Kind::closed, {}};
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return {Incoming::Kind::timeout, {}};
      pollfd ready{fd_, POLLIN, 0};
      const int polled = ::poll(&ready, 1, static_cast<int>(std::min<long long>(left.count(), 60000)));
      if (polled < 0 && errno != EINTR) closed_ = true;
      if (polled <= 0) continue;
      char chunk[1 << 16];
      const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) {
        closed_ = true;
        continue;
      }
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  int fd_;
  std::string buffer_;
  std::size_t scanned_ = 0;  // bytes of buffer_ known to hold no NUL
  bool closed_ = false;
};

}  // namespace graspdb::cli::chromium
