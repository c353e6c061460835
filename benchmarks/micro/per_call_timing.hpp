#pragma once
// Times each call of a benchmark on its own, on interleaved inputs: `timed(state, counter, n,
// call)` runs `call(i % n)` once per iteration and reports the wall and thread-CPU median and
// 90th percentile per call (median_us, p90_us, cpu_median_us, cpu_p90_us; the thread's CPU
// clock is not inflated by other processes on a shared machine) and the heap allocations per
// call read from `counter` (an atomic the executable's allocation hook increments).

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <ctime>
#include <vector>

#include <benchmark/benchmark.h>

namespace graspdb::bench {

inline double thread_cpu_micros() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

template <typename Counter, typename Call>
void timed(benchmark::State& state, const Counter& counter, std::size_t n, Call&& call) {
  std::vector<double> wall, cpu;
  wall.reserve(4096);
  cpu.reserve(4096);
  std::size_t i = 0;
  const auto before = counter.load();
  for (auto _ : state) {
    const double cpu_start = thread_cpu_micros();
    const auto start = std::chrono::steady_clock::now();
    call(i++ % n);
    const auto stop = std::chrono::steady_clock::now();
    const double cpu_stop = thread_cpu_micros();
    if (wall.size() < wall.capacity()) {
      wall.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
      cpu.push_back(cpu_stop - cpu_start);
    }
  }
  const auto allocated = counter.load() - before;
  state.counters["mallocs_per_call"] =
      state.iterations() > 0 ? static_cast<double>(allocated) / static_cast<double>(state.iterations()) : 0.0;
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  if (!wall.empty()) {
    state.counters["median_us"] = wall[wall.size() / 2];
    state.counters["p90_us"] = wall[wall.size() * 9 / 10];
    state.counters["cpu_median_us"] = cpu[cpu.size() / 2];
    state.counters["cpu_p90_us"] = cpu[cpu.size() * 9 / 10];
  }
}

}  // namespace graspdb::bench
