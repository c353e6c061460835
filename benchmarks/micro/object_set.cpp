// Time to make one model of the labelled object set, per family: the generator alone
// (`generate_object`, a different seed each call) and the whole model as `graspdb generate`
// makes it (`generate_model`: generator, two mass-property passes, rescale and centring),
// plus the model at the four scales with their radii (`scaled_model_mesh` and
// `mass_properties`, as a build prepares them). Counters: triangles per model and heap
// allocations per call.

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "graspdb/dataset/families.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/dataset/object_set.hpp"
#include "graspdb/geometry/mass_properties.hpp"

namespace {
std::atomic<long> allocations{0};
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

template <class Call>
void run(benchmark::State& state, Call call) {
  std::uint64_t seed = 0;
  std::size_t triangles = 0;
  std::size_t models = 0;
  const long before = allocations.load();
  for (auto _ : state) {
    const std::size_t t = call(seed++);
    benchmark::DoNotOptimize(t);
    triangles += t;
    ++models;
  }
  state.counters["allocs"] = benchmark::Counter(static_cast<double>(allocations.load() - before),
                                                benchmark::Counter::kAvgIterations);
  state.counters["triangles"] = static_cast<double>(triangles) / static_cast<double>(models);
}

void BM_GenerateObject(benchmark::State& state, const graspdb::ObjectFamily* family) {
  run(state, [family](std::uint64_t seed) {
    graspdb::Rng rng(seed);
    return graspdb::generate_object(*family, rng).triangles.size();
  });
}

void BM_GenerateModel(benchmark::State& state, std::uint32_t index) {
  run(state, [index](std::uint64_t seed) {
    // Model ids index, index + 17, ...: the same family, a different model each call.
    const auto n = static_cast<std::uint32_t>(graspdb::object_families.size());
    return graspdb::generate_model(index + n * static_cast<std::uint32_t>(seed % 1000), 1)
        .mesh.triangles.size();
  });
}

void BM_ScaledModels(benchmark::State& state, std::uint32_t index) {
  const graspdb::ObjectModel model = graspdb::generate_model(index, 1);
  run(state, [&model](std::uint64_t) {
    std::size_t triangles = 0;
    for (const double scale : graspdb::database_scales) {
      const graspdb::TriMesh mesh = graspdb::scaled_model_mesh(model.mesh, 1.0, scale);
      benchmark::DoNotOptimize(graspdb::mass_properties(mesh).approximate_radius);
      triangles = mesh.triangles.size();
    }
    return triangles;
  });
}

const bool registered = [] {
  for (std::uint32_t i = 0; i < graspdb::object_families.size(); ++i) {
    const graspdb::ObjectFamily& c = graspdb::object_families[i];
    const std::string name(c.name);
    benchmark::RegisterBenchmark(("BM_GenerateObject/" + name).c_str(), BM_GenerateObject, &c)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_GenerateModel/" + name).c_str(), BM_GenerateModel, i)
        ->Unit(benchmark::kMicrosecond);
  }
  for (std::uint32_t i : {8u, 10u}) {  // a mug and a bowl, the largest meshes
    benchmark::RegisterBenchmark(
        ("BM_ScaledModels/" + std::string(graspdb::object_families[i].name)).c_str(),
        BM_ScaledModels, i)
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
