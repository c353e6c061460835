// Per-call cost of the per-model geometry kernels the database builder runs once per model and
// scale: mass_properties (topology + exact solid integrals + adaptive surface radii),
// analyze_topology alone, and principal_axes, on tori of about 1k, 10k and 100k triangles.
// The "allocs" counter is heap allocations per call with reused scratch (expected 0 for the
// scratch overloads).

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/principal_axes.hpp"
#include "graspdb/geometry/topology.hpp"

namespace {
std::atomic<long> allocations{0};
// Out of line so that the compiler does not pair a visible operator new with std::free.
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }

namespace {

// make_torus(1, 0.3, M, N) has 2 M N triangles: 1000, 10000, 100000 for the three sizes.
graspdb::TriMesh torus_for(std::int64_t size) {
  switch (size) {
    case 1000:
      return graspdb::make_torus(1.0, 0.3, 25, 20);
    case 10000:
      return graspdb::make_torus(1.0, 0.3, 100, 50);
    default:
      return graspdb::make_torus(1.0, 0.3, 250, 200);
  }
}

template <class Call>
void run(benchmark::State& state, Call call) {
  const graspdb::TriMesh mesh = torus_for(state.range(0));
  graspdb::TopologyScratch scratch;
  call(mesh, scratch);
  const long before = allocations.load();
  for (auto _ : state) call(mesh, scratch);
  state.counters["allocs"] = benchmark::Counter(static_cast<double>(allocations.load() - before),
                                                benchmark::Counter::kAvgIterations);
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.triangles.size()));
}

void BM_MassProperties(benchmark::State& state) {
  run(state, [](const graspdb::TriMesh& mesh, graspdb::TopologyScratch& scratch) {
    benchmark::DoNotOptimize(graspdb::mass_properties(mesh, scratch));
  });
}

void BM_AnalyzeTopology(benchmark::State& state) {
  run(state, [](const graspdb::TriMesh& mesh, graspdb::TopologyScratch& scratch) {
    benchmark::DoNotOptimize(graspdb::analyze_topology(mesh, scratch));
  });
}

void BM_PrincipalAxes(benchmark::State& state) {
  run(state, [](const graspdb::TriMesh& mesh, graspdb::TopologyScratch&) {
    benchmark::DoNotOptimize(graspdb::principal_axes(mesh));
  });
}

BENCHMARK(BM_MassProperties)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyzeTopology)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrincipalAxes)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
