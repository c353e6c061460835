#include "graspdb/core/parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"

namespace graspdb {
namespace {

using std::chrono::milliseconds;

// The thread counts every multi-thread case runs at: inline, two, more than the cores.
constexpr int thread_counts[] = {1, 2, 7};

// A value that depends on its index only.
std::uint64_t item_value(std::size_t i) {
  Rng rng = Rng::derived(42, i);
  std::uint64_t x = 0;
  for (int k = 0; k < 100; ++k) x ^= rng();
  return x;
}

// Items of different lengths, so they finish out of index order on several threads.
void uneven_pause(std::size_t i) { std::this_thread::sleep_for(std::chrono::microseconds(200 * ((i * 7) % 5))); }

std::vector<std::size_t> indices(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), std::size_t{0});
  return v;
}

TEST(ParallelMap, ResultsComeInIndexOrderAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    const auto results = parallel_map(40, threads, no_scratch, [](std::size_t i, NoScratch&) {
      uneven_pause(i);
      return i;
    });
    EXPECT_EQ(results, indices(40)) << threads << " threads";
  }
}

TEST(ParallelMap, ResultsAreIdenticalAtAnyThreadCount) {
  const auto work = [](std::size_t i, NoScratch&) { return item_value(i); };
  const std::vector<std::uint64_t> inline_run = parallel_map(300, 1, no_scratch, work);
  ASSERT_EQ(inline_run.size(), 300u);
  for (const int threads : {2, 7, 0}) {
    EXPECT_EQ(parallel_map(300, threads, no_scratch, work), inline_run) << threads << " threads";
  }
}

TEST(ParallelMap, OneThreadComputesEveryItemOnTheCallingThread) {
  std::vector<std::thread::id> ran_on;
  const auto results = parallel_map(5, 1, no_scratch, [&](std::size_t i, NoScratch&) {
    ran_on.push_back(std::this_thread::get_id());
    return i;
  });
  EXPECT_EQ(results, indices(5));
  EXPECT_EQ(ran_on, std::vector<std::thread::id>(5, std::this_thread::get_id()));
}

// A scratch that knows the thread that made it and how many items hold it now.
struct Probe {
  std::thread::id owner = std::this_thread::get_id();
  std::unique_ptr<std::atomic<int>> holders = std::make_unique<std::atomic<int>>(0);
};

TEST(ParallelMap, EachScratchServesOneThreadOneItemAtATimeAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    std::atomic<int> made{0};
    const auto make_probe = [&] {
      ++made;
      return Probe{};
    };
    const auto results = parallel_map(60, threads, make_probe, [](std::size_t i, Probe& p) {
      const bool alone = p.holders->fetch_add(1) == 0;
      uneven_pause(i);
      p.holders->fetch_sub(1);
      return std::pair{alone && p.owner == std::this_thread::get_id(), p.owner};
    });
    std::set<std::thread::id> owners;
    for (const auto& [ok, owner] : results) {
      EXPECT_TRUE(ok) << threads << " threads";
      owners.insert(owner);
    }
    EXPECT_LE(made.load(), threads);
    EXPECT_EQ(owners.size(), static_cast<std::size_t>(made.load())) << "one scratch per computing thread";
  }
}

TEST(ParallelMap, RethrowsTheExceptionOfTheLowestFailingIndexAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    // Item 5 fails late, item 6 at once: on several threads 6 fails first, yet 5's is thrown.
    const auto work = [](std::size_t i, NoScratch&) {
      if (i == 5) {
        std::this_thread::sleep_for(milliseconds(20));
        throw Error("item 5", "", "fails late");
      }
      if (i == 6) throw std::logic_error("item 6 fails at once");
      return i;
    };
    try {
      (void)parallel_map(40, threads, no_scratch, work);
      ADD_FAILURE() << "nothing thrown at " << threads << " threads";
    } catch (const Error& e) {
      EXPECT_EQ(e.input(), "item 5") << threads << " threads";
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw '" << e.what() << "' at " << threads << " threads";
    }
  }
}

TEST(ParallelMap, NoItemStartsAfterAFailureAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    std::atomic<int> started{0};
    const auto work = [&](std::size_t i, NoScratch&) {
      ++started;
      if (i == 3) throw Error("item 3", "", "fails");
      std::this_thread::sleep_for(milliseconds(20));
      return i;
    };
    EXPECT_THROW((void)parallel_map(1000, threads, no_scratch, work), Error);
    if (threads == 1) {
      EXPECT_EQ(started.load(), 4);
    } else {
      // Only items already running beside item 3, or taken in the moment it failed, start.
      EXPECT_LE(started.load(), 4 + 2 * threads) << threads << " threads";
    }
  }
}

TEST(ParallelMap, AStopStartsNoFurtherItemAndReturnsThePrefixThatRanAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    std::stop_source stop;
    const auto work = [&](std::size_t i, NoScratch&) {
      if (i == 10) stop.request_stop();
      else std::this_thread::sleep_for(milliseconds(5));
      return i;
    };
    const auto results = parallel_map(1000, threads, no_scratch, work, stop.get_token());
    if (threads == 1) {
      EXPECT_EQ(results.size(), 11u);
    } else {
      EXPECT_GE(results.size(), 11u);
      EXPECT_LE(results.size(), 11u + 2u * static_cast<std::size_t>(threads)) << threads << " threads";
    }
    EXPECT_EQ(results, indices(results.size()));
  }
}

TEST(ParallelMap, AStopRequestedBeforeTheCallRunsNothingAtThreadCountTwo) {
  std::stop_source stop;
  stop.request_stop();
  std::atomic<int> made{0};
  const auto make = [&] {
    ++made;
    return NoScratch{};
  };
  const auto results = parallel_map(10, 2, make, [](std::size_t i, NoScratch&) { return i; }, stop.get_token());
  EXPECT_TRUE(results.empty());
  EXPECT_EQ(made.load(), 0);
}

TEST(ParallelMap, ZeroItemsRunNothingAndMakeNoScratchAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    std::atomic<int> made{0};
    const auto make = [&] {
      ++made;
      return NoScratch{};
    };
    EXPECT_TRUE(parallel_map(0, threads, make, [](std::size_t i, NoScratch&) { return i; }).empty());
    EXPECT_EQ(made.load(), 0);
  }
}

TEST(ParallelMap, MoreThreadsThanItemsRunEachItemOnceOnAtMostOneThreadEachThreadCount7) {
  std::atomic<int> made{0};
  const auto make = [&] {
    ++made;
    return Probe{};
  };
  const auto results = parallel_map(3, 7, make, [](std::size_t i, Probe& p) {
    std::this_thread::sleep_for(milliseconds(5));
    return std::pair{i, p.owner};
  });
  ASSERT_EQ(results.size(), 3u);
  std::set<std::thread::id> owners;
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].first, i);
    owners.insert(results[i].second);
  }
  EXPECT_LE(made.load(), 3);
  EXPECT_LE(owners.size(), 3u);
}

TEST(ParallelMap, NegativeThreadsAreRefused) {
  EXPECT_THROW((void)parallel_map(3, -1, no_scratch, [](std::size_t i, NoScratch&) { return i; }), Error);
}

// What the calling thread saw of a `parallel_consume` run, in order.
struct ConsumeLog {
  std::vector<std::size_t> started, consumed;
  std::vector<std::string> events;  // "s3", "c3", ...
  std::vector<std::thread::id> consumer_threads;
};

ConsumerHooks logging_hooks(ConsumeLog& log) {
  ConsumerHooks hooks;
  hooks.started = [&log](std::size_t i) {
    log.started.push_back(i);
    log.events.push_back("s" + std::to_string(i));
  };
  return hooks;
}

TEST(ParallelConsume, TheConsumerSeesEveryIndexOnceInOrderOnTheCallingThreadAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    ConsumeLog log;
    std::vector<std::uint64_t> values;
    const auto work = [](std::size_t i, NoScratch&) {
      uneven_pause(i);
      return item_value(i);
    };
    const std::size_t n = parallel_consume(50, threads, no_scratch, work, [&](std::size_t i, std::uint64_t&& v) {
      log.consumed.push_back(i);
      log.consumer_threads.push_back(std::this_thread::get_id());
      values.push_back(v);
    });
    EXPECT_EQ(n, 50u);
    EXPECT_EQ(log.consumed, indices(50)) << threads << " threads";
    EXPECT_EQ(log.consumer_threads, std::vector<std::thread::id>(50, std::this_thread::get_id()));
    EXPECT_EQ(values, parallel_map(50, 1, no_scratch, work));
  }
}

TEST(ParallelConsume, StartedComesInIndexOrderAndBeforeEachItemsConsumerAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    ConsumeLog log;
    const auto work = [](std::size_t i, NoScratch&) {
      uneven_pause(i);
      return i;
    };
    (void)parallel_consume(30, threads, no_scratch, work, [&](std::size_t i, std::size_t&&) {
      log.consumed.push_back(i);
      log.events.push_back("c" + std::to_string(i));
    }, logging_hooks(log));
    EXPECT_EQ(log.started, indices(30)) << threads << " threads";
    EXPECT_EQ(log.consumed, indices(30)) << threads << " threads";
    for (std::size_t i = 0; i < 30; ++i) {
      const auto at = [&](const std::string& e) { return std::find(log.events.begin(), log.events.end(), e); };
      EXPECT_LT(at("s" + std::to_string(i)), at("c" + std::to_string(i))) << "item " << i;
    }
  }
}

TEST(ParallelConsume, OneThreadAlternatesEachItemWithItsConsumerOnTheCallingThread) {
  ConsumeLog log;
  std::vector<std::thread::id> work_threads;
  const auto work = [&](std::size_t i, NoScratch&) {
    log.events.push_back("w" + std::to_string(i));
    work_threads.push_back(std::this_thread::get_id());
    return i;
  };
  (void)parallel_consume(3, 1, no_scratch, work,
                         [&](std::size_t i, std::size_t&&) { log.events.push_back("c" + std::to_string(i)); },
                         logging_hooks(log));
  EXPECT_EQ(log.events, (std::vector<std::string>{"s0", "w0", "c0", "s1", "w1", "c1", "s2", "w2", "c2"}));
  EXPECT_EQ(work_threads, std::vector<std::thread::id>(3, std::this_thread::get_id()));
}

TEST(ParallelConsume, SeveralThreadCountsComputeOffTheCallingThreadWhichOnlyConsumes) {
  for (const int threads : {2, 7}) {
    const auto work = [](std::size_t i, NoScratch&) {
      uneven_pause(i);
      return std::this_thread::get_id();
    };
    std::size_t on_caller = 0;
    (void)parallel_consume(20, threads, no_scratch, work, [&](std::size_t, std::thread::id&& id) {
      on_caller += id == std::this_thread::get_id();
    });
    EXPECT_EQ(on_caller, 0u) << threads << " threads";
  }
}

TEST(ParallelConsume, APollThatRequestsAStopEndsTheRunBetweenItemsAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    std::stop_source stop;
    std::atomic<std::size_t> ran{0};
    std::vector<std::size_t> consumed;
    ConsumerHooks hooks;
    hooks.stop = stop.get_token();
    hooks.poll = [&] {
      if (consumed.size() >= 5) stop.request_stop();
    };
    const auto work = [&](std::size_t i, NoScratch&) {
      ++ran;
      std::this_thread::sleep_for(milliseconds(5));
      return i;
    };
    const std::size_t n = parallel_consume(200, threads, no_scratch, work,
                                           [&](std::size_t i, std::size_t&&) { consumed.push_back(i); }, hooks);
    EXPECT_EQ(n, consumed.size());
    EXPECT_EQ(consumed, indices(n)) << "every item that ran is consumed, in order";
    EXPECT_EQ(ran.load(), n);
    if (threads == 1) {
      EXPECT_EQ(n, 5u);
    } else {
      EXPECT_GE(n, 5u);
      EXPECT_LT(n, 200u) << threads << " threads";
    }
  }
}

TEST(ParallelConsume, AStopBeforeTheFirstItemStartsNothingAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    std::stop_source stop;
    ConsumeLog log;
    ConsumerHooks hooks = logging_hooks(log);
    hooks.stop = stop.get_token();
    int polls = 0;
    hooks.poll = [&] {
      ++polls;
      stop.request_stop();
    };
    std::atomic<int> ran{0};
    const std::size_t n = parallel_consume(10, threads, no_scratch, [&](std::size_t i, NoScratch&) {
      ++ran;
      return i;
    }, [&](std::size_t i, std::size_t&&) { log.consumed.push_back(i); }, hooks);
    EXPECT_EQ(n, 0u);
    EXPECT_EQ(polls, 1);
    EXPECT_EQ(ran.load(), 0);
    EXPECT_TRUE(log.started.empty());
    EXPECT_TRUE(log.consumed.empty());
  }
}

TEST(ParallelConsume, AFailedItemIsRethrownOnceEveryItemBeforeItIsConsumedAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    const auto work = [](std::size_t i, NoScratch&) {
      if (i == 4) {
        std::this_thread::sleep_for(milliseconds(20));
        throw Error("item 4", "", "fails late");
      }
      if (i == 7) throw std::logic_error("item 7 fails at once");
      return i;
    };
    std::vector<std::size_t> consumed;
    try {
      (void)parallel_consume(40, threads, no_scratch, work, [&](std::size_t i, std::size_t&&) { consumed.push_back(i); });
      ADD_FAILURE() << "nothing thrown at " << threads << " threads";
    } catch (const Error& e) {
      EXPECT_EQ(e.input(), "item 4");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw '" << e.what() << "' at " << threads << " threads";
    }
    EXPECT_EQ(consumed, indices(4)) << threads << " threads";
  }
}

TEST(ParallelConsume, AConsumerExceptionIsRethrownAfterTheRunningItemsFinishAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    std::atomic<int> running{0};
    std::atomic<std::size_t> ran{0};
    const auto work = [&](std::size_t i, NoScratch&) {
      ++running;
      ++ran;
      std::this_thread::sleep_for(milliseconds(5));
      --running;
      return i;
    };
    std::vector<std::size_t> consumed;
    const auto consume = [&](std::size_t i, std::size_t&&) {
      consumed.push_back(i);
      if (i == 2) throw Error("consumer", "", "refuses item 2");
    };
    EXPECT_THROW((void)parallel_consume(200, threads, no_scratch, work, consume), Error);
    EXPECT_EQ(running.load(), 0) << "no item still runs once the call has thrown";
    EXPECT_EQ(consumed, indices(3));
    EXPECT_LT(ran.load(), 200u) << threads << " threads";
  }
}

TEST(ParallelConsume, PollRunsWhileItemsComputeAtThreadCountTwo) {
  std::atomic<int> polls{0};
  ConsumerHooks hooks;
  hooks.poll_interval = milliseconds(10);
  hooks.poll = [&] { ++polls; };
  (void)parallel_consume(1, 2, no_scratch, [](std::size_t i, NoScratch&) {
    std::this_thread::sleep_for(milliseconds(300));
    return i;
  }, [](std::size_t, std::size_t&&) {}, hooks);
  EXPECT_GE(polls.load(), 5);
}

TEST(ParallelConsume, ZeroItemsCallNoHookAtEveryThreadCount) {
  for (const int threads : thread_counts) {
    ConsumeLog log;
    ConsumerHooks hooks = logging_hooks(log);
    int polls = 0;
    hooks.poll = [&] { ++polls; };
    const std::size_t n = parallel_consume(0, threads, no_scratch, [](std::size_t i, NoScratch&) { return i; },
                                           [&](std::size_t i, std::size_t&&) { log.consumed.push_back(i); }, hooks);
    EXPECT_EQ(n, 0u);
    EXPECT_EQ(polls, 0);
    EXPECT_TRUE(log.started.empty());
    EXPECT_TRUE(log.consumed.empty());
  }
}

}  // namespace
}  // namespace graspdb
