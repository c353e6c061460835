#pragma once
/// \file
/// The state the threads of one `parallel_map` or `parallel_consume` call share: the next
/// index to hand out, each item's result or exception, and the threads still computing.

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"

namespace graspdb::detail {

/// What `make_scratch()` returns.
template <class MakeScratch>
using scratch_t = std::invoke_result_t<const MakeScratch&>;

/// What `work(i, scratch)` returns.
template <class MakeScratch, class Work>
using item_result_t =
    std::remove_cvref_t<std::invoke_result_t<const Work&, std::size_t, scratch_t<MakeScratch>&>>;

/// Threads a `threads` setting asks for: itself when positive, 0 for every hardware thread.
inline std::size_t resolved_threads(int threads) {
  if (threads < 0) throw Error("parallel work", "threads", "must be non-negative (0: all cores)");
  if (threads > 0) return static_cast<std::size_t>(threads);
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

/// One run's shared state. Indices are handed out in order under the mutex, so the items
/// taken are always a prefix [0, taken) of the indices. A result slot is written, without
/// the lock, only by the thread that took its index, and then marked done under the lock:
/// whoever sees it done under the lock (or after joining that thread) may read it.
template <class R>
class IndexedRun {
 public:
  IndexedRun(std::size_t count, std::stop_token stop)
      : results_(count), errors_(count), done_(count, 0), stop_(std::move(stop)) {}

  std::size_t count() const noexcept { return results_.size(); }

  /// The next index to compute, or none once every index is out, the caller's stop is
  /// requested or the run halted.
  std::optional<std::size_t> take() {
    std::size_t index = 0;
    {
      std::lock_guard lock(mutex_);
      if (taken_ == count() || halted_ || stop_.stop_requested()) return std::nullopt;
      index = taken_++;
    }
    changed_.notify_one();
    return index;
  }

  void finish(std::size_t i, R&& result) {
    results_[i].emplace(std::move(result));
    mark_done(i, false);
  }

  /// Item `i` threw `error`: no further item starts.
  void fail(std::size_t i, std::exception_ptr error) {
    errors_[i] = std::move(error);
    mark_done(i, true);
  }

  /// No further item starts (the caller's own failure).
  void halt() {
    std::lock_guard lock(mutex_);
    halted_ = true;
  }

  /// A computing thread took its last item and finished it.
  void thread_exited() {
    {
      std::lock_guard lock(mutex_);
      ++exited_;
    }
    changed_.notify_one();
  }

  /// What the consumer may act on.
  struct Progress {
    /// Items handed out so far.
    std::size_t taken = 0;
    /// The items [consumed, ready) are done (with a result or an exception).
    std::size_t ready = 0;
    /// Every computing thread has exited: nothing more will be taken or finish.
    bool ended = false;
  };

  /// Waits up to `timeout` for news past what the consumer has seen: an item handed out
  /// after `announced`, item `consumed` done, or every one of `threads` threads exited.
  Progress wait(std::size_t announced, std::size_t consumed, std::size_t threads,
                std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [&] {
      return taken_ > announced || (consumed < taken_ && done_[consumed]) || exited_ == threads;
    });
    std::size_t ready = consumed;
    while (ready < taken_ && done_[ready]) ++ready;
    return {taken_, ready, exited_ == threads};
  }

  /// Item `i`'s exception, or null; read only once `i` is seen done or its thread joined.
  const std::exception_ptr& error(std::size_t i) const noexcept { return errors_[i]; }
  /// Item `i`'s result, moved out; same condition, and only when `error(i)` is null.
  R release(std::size_t i) { return std::move(*results_[i]); }

  /// After every thread is joined: the results of the items taken, in index order, or the
  /// exception of the lowest index that threw.
  std::vector<R> results_in_order() {
    for (std::size_t i = 0; i < taken_; ++i) {
      if (errors_[i]) std::rethrow_exception(errors_[i]);
    }
    std::vector<R> out;
    out.reserve(taken_);
    for (std::size_t i = 0; i < taken_; ++i) out.push_back(release(i));
    return out;
  }

 private:
  void mark_done(std::size_t i, bool halt) {
    {
      std::lock_guard lock(mutex_);
      done_[i] = 1;
      halted_ = halted_ || halt;
    }
    changed_.notify_one();
  }

  std::vector<std::optional<R>> results_;
  std::vector<std::exception_ptr> errors_;
  std::mutex mutex_;
  std::condition_variable changed_;
  // Guarded by mutex_.
  std::vector<char> done_;
  std::size_t taken_ = 0;
  std::size_t exited_ = 0;
  bool halted_ = false;
  std::stop_token stop_;
};

/// One computing thread's loop: takes indices until none is left, with its own scratch made
/// before its first item (a failure to make it counts as that item's).
template <class R, class MakeScratch, class Work>
void compute_items(IndexedRun<R>& run, const MakeScratch& make_scratch, const Work& work) {
  std::optional<scratch_t<MakeScratch>> scratch;
  while (const std::optional<std::size_t> i = run.take()) {
    try {
      if (!scratch) scratch.emplace(make_scratch());
      run.finish(*i, R(work(*i, *scratch)));
    } catch (...) {
      run.fail(*i, std::current_exception());
    }
  }
}

/// Starts `n` threads running `body`; when one cannot start, halts `run` and rethrows (the
/// threads started are joined as `threads` is destroyed).
template <class R, class Body>
void start_threads(std::vector<std::jthread>& threads, std::size_t n, IndexedRun<R>& run,
                   const Body& body) {
  threads.reserve(n);
  try {
    for (std::size_t t = 0; t < n; ++t) threads.emplace_back(body);
  } catch (...) {
    run.halt();
    throw;
  }
}

}  // namespace graspdb::detail
