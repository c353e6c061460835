#pragma once
/// \file
/// The toolkit's one worker pool, for indexed work whose results must not depend on the
/// thread count: `parallel_map` computes `work(i, scratch)` for every index i in [0, count)
/// and returns the results in index order; `parallel_consume` hands each result, in index
/// order, to a consumer on the calling thread while the other items are still computing (the
/// batch builder's single database writer). The planners and the builder run all their
/// parallel work through these two functions.
///
/// Threading guarantees, for both:
/// - Indices are handed out in increasing order, one at a time, to whichever thread is free.
///   The items that run are therefore always a prefix [0, k) of the indices (k < count only
///   after a stop or a failure), and each runs once, on one thread.
/// - `threads` is the number of threads that compute: 0 means one per hardware thread, 1 runs
///   everything on the calling thread without creating a thread, and no more threads than
///   items are created. Every thread created is joined before the call returns or throws.
/// - `work` is called concurrently from several threads: it may read shared state that nobody
///   writes during the call (a const model, the inputs of its index) and write only its
///   scratch and what it returns.
/// - Scratch: each computing thread calls `make_scratch()` once, on itself, before its first
///   item, and passes that object to each of its items; a scratch is thus only ever used by one
///   thread, one item at a time, and needs no lock (a planner's `HandScratch`).
/// - Stop: a stop token is checked each time an index is handed out; once a stop is requested
///   no further item starts, and the items running finish.
/// - Exceptions: an exception thrown by an item (or by `make_scratch`) stops the handing out
///   as a stop does; once the running items have finished, the exception of the lowest index
///   that threw is rethrown on the calling thread. That is the exception a run on one thread
///   throws, at any thread count: an item of a higher index can only have been running beside
///   it, and its exception, which a one-thread run never reaches, is discarded; no exception
///   ever leaves a worker thread.

#include <algorithm>
#include <chrono>
#include <concepts>
#include <cstddef>
#include <functional>
#include <optional>
#include <stop_token>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "graspdb/core/detail/indexed_run.hpp"

namespace graspdb {

/// `work(i, scratch)`: computes item `i` with the calling thread's scratch (made by
/// `make_scratch()`, movable) and returns its result (not void).
template <class Work, class MakeScratch>
concept IndexedWork =
    std::invocable<const MakeScratch&> && std::move_constructible<detail::scratch_t<MakeScratch>> &&
    std::invocable<const Work&, std::size_t, detail::scratch_t<MakeScratch>&> &&
    !std::is_void_v<detail::item_result_t<MakeScratch, Work>>;

/// The scratch of work that keeps no per-thread state.
struct NoScratch {};

/// The `make_scratch` of work that keeps no per-thread state: `work(i, NoScratch&)`.
inline constexpr struct MakeNoScratch {
  constexpr NoScratch operator()() const noexcept { return {}; }
} no_scratch{};

/// Computes `work(i, scratch)` for i in [0, count) on `threads` threads (the calling thread
/// is one of them) and returns the results in index order: the same results at any thread
/// count when `work` depends only on `i`. After a `stop`, the results of the items that ran,
/// [0, k). Throws what the lowest failing index threw, and `Error` for negative `threads`
/// (see the file comment for the guarantees).
template <class MakeScratch, class Work>
  requires IndexedWork<Work, MakeScratch>
[[nodiscard]] std::vector<detail::item_result_t<MakeScratch, Work>> parallel_map(
    std::size_t count, int threads, const MakeScratch& make_scratch, const Work& work,
    std::stop_token stop = {}) {
  using Result = detail::item_result_t<MakeScratch, Work>;
  const std::size_t computing = std::min(count, detail::resolved_threads(threads));
  detail::IndexedRun<Result> run(count, std::move(stop));
  {
    const auto compute = [&] { detail::compute_items(run, make_scratch, work); };
    std::vector<std::jthread> helpers;
    if (computing > 1) detail::start_threads(helpers, computing - 1, run, compute);
    compute();
  }
  return run.results_in_order();
}

/// What `parallel_consume` tells its caller besides the results, and how it is stopped. The
/// hooks run on the calling thread, never concurrently with each other or the consumer.
struct ConsumerHooks {
  /// Checked each time an index is handed out: once requested, no further item starts.
  std::stop_token stop;
  /// Item `i` has been handed to a computing thread: called in index order, for every item
  /// that runs, before `consume(i, ...)` (and possibly after the item has finished).
  std::function<void(std::size_t)> started;
  /// Called before the first item, then between items on one thread, or after each batch of
  /// news and at least every `poll_interval` while threads compute: where a caller checks a
  /// request of its own, such as a signal that must stop the run through `stop`.
  std::function<void()> poll;
  std::chrono::milliseconds poll_interval{100};
};

/// Computes `work(i, scratch)` for i in [0, count) and calls `consume(i, result)` on the
/// calling thread for each, in index order, as soon as item i and every item before it are
/// done. With `threads` 1 the calling thread alternates: item i, then its consumer; with more,
/// up to `threads` new threads compute and the calling thread only consumes (and runs the
/// hooks). Returns the number of items consumed: `count`, or fewer after a stop.
///
/// Failures: when item f throws, `consume` is called for every item before f and no other;
/// the call rethrows f's exception (the lowest failing index) once the running items have
/// finished. An exception from `consume` or a hook stops the handing out likewise and is
/// rethrown once the running items have finished. Also throws `Error` for negative `threads`.
template <class MakeScratch, class Work, class Consume>
  requires IndexedWork<Work, MakeScratch> &&
           std::invocable<Consume&, std::size_t, detail::item_result_t<MakeScratch, Work>&&>
std::size_t parallel_consume(std::size_t count, int threads, const MakeScratch& make_scratch,
                             const Work& work, Consume&& consume, const ConsumerHooks& hooks = {}) {
  using Result = detail::item_result_t<MakeScratch, Work>;
  const std::size_t asked = detail::resolved_threads(threads);
  if (count == 0) return 0;
  const auto poll = [&] {
    if (hooks.poll) hooks.poll();
  };
  const auto started = [&](std::size_t i) {
    if (hooks.started) hooks.started(i);
  };
  if (asked == 1) {
    std::optional<detail::scratch_t<MakeScratch>> scratch;
    for (std::size_t i = 0; i < count; ++i) {
      poll();
      if (hooks.stop.stop_requested()) return i;
      started(i);
      if (!scratch) scratch.emplace(make_scratch());
      Result result = work(i, *scratch);
      consume(i, std::move(result));
    }
    return count;
  }

  poll();
  if (hooks.stop.stop_requested()) return 0;
  const std::size_t computing = std::min(count, asked);
  detail::IndexedRun<Result> run(count, hooks.stop);
  std::vector<std::jthread> computing_threads;  // joined last, after any rethrow below
  std::size_t announced = 0;
  std::size_t consumed = 0;
  try {
    detail::start_threads(computing_threads, computing, run, [&] {
      detail::compute_items(run, make_scratch, work);
      run.thread_exited();
    });
    while (true) {
      const auto news = run.wait(announced, consumed, computing, hooks.poll_interval);
      for (; announced < news.taken; ++announced) started(announced);
      for (; consumed < news.ready; ++consumed) {
        if (run.error(consumed)) std::rethrow_exception(run.error(consumed));
        consume(consumed, run.release(consumed));
      }
      if (news.ended && consumed == news.taken) break;
      poll();
    }
  } catch (...) {
    run.halt();
    throw;
  }
  return consumed;
}

}  // namespace graspdb
