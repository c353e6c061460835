#pragma once
// Counts every heap allocation of the benchmark process by replacing the global operator new,
// so each benchmark can report how many its call makes (the toolkit's kernels: none). Include
// it in exactly one file of an executable (each bench_<kernel> is one file).

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#include <benchmark/benchmark.h>

namespace graspdb::bench {
inline std::atomic<std::size_t> allocations{0};

/// Allocations per iteration since `before` (a reading of `allocations`).
inline double allocations_per_call(const benchmark::State& state, std::size_t before) {
  return double(allocations.load() - before) / double(state.iterations());
}
}  // namespace graspdb::bench

// GCC 12 mistakes the replaced pair for a mismatch once it inlines them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  ++graspdb::bench::allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
