#pragma once
/// \file
/// Time limits as bounds: a `Deadline` is a moment on a clock, fixed when the work it limits
/// starts (a CLI command fixes it before it loads its input), and long loops ask it before
/// each unit of work whether to start another. The clock is a parameter: a test drives a limit
/// with a clock of its own and checks the bound without measuring wall time.

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <utility>

namespace graspdb {

/// Seconds on a monotonic clock from an arbitrary origin. It is read from every thread a
/// limited computation runs on, so it must be safe to call concurrently.
using SecondsClock = std::function<double()>;

/// `std::chrono::steady_clock` in seconds: the clock of every deadline unless one is given.
inline double steady_seconds() noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// A moment on a clock. Copies share the moment and the clock; const use from many threads
/// is safe when the clock's is.
class Deadline {
 public:
  /// `seconds` from now on `clock`; +infinity never passes, 0 has passed already.
  explicit Deadline(double seconds, SecondsClock clock = steady_seconds)
      : clock_(std::move(clock)), end_(clock_() + seconds) {}

  /// A deadline that never passes, on the steady clock (`now()` still reads it).
  static Deadline never() { return Deadline(std::numeric_limits<double>::infinity()); }

  /// Whether the clock has reached the deadline: work not yet started should not start.
  bool passed() const { return clock_() >= end_; }
  /// The clock's reading (s), for measuring how long the limited work took.
  double now() const { return clock_(); }
  /// Seconds left (negative once passed).
  double remaining() const { return end_ - clock_(); }

  /// This deadline or `seconds` from now on its clock, whichever comes first: a computation's
  /// own limit inside the limit of the command that runs it.
  Deadline within(double seconds) const {
    Deadline sooner = *this;
    sooner.end_ = std::min(end_, clock_() + seconds);
    return sooner;
  }

 private:
  SecondsClock clock_;
  double end_;
};

}  // namespace graspdb
