// Grasp-quality kernels: epsilon (fast and Qhull), volume, the form-closure test and wrench
// construction, for 3, 4, 5, 8 and 16 contacts, point and soft contacts at 8 edges and point
// contacts at 16. Every call gets a different grasp from a precomputed seeded list
// (interleaved inputs: a hot loop on one grasp flatters the caches), each call is timed on
// its own, and the counters report the median and 90th percentile per call in microseconds
// and the malloc calls per call (0 means the kernel ran allocation-free).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/contact/soft_finger.hpp"
#include "graspdb/contact/wrenches.hpp"
#include "graspdb/quality/closure.hpp"
#include "graspdb/quality/epsilon.hpp"
#include "graspdb/quality/volume.hpp"

namespace {

std::atomic<long> allocations{0};

}  // namespace

// Every heap allocation of the process goes through malloc (operator new, Eigen's dynamic
// matrices, Qhull), so counting malloc calls shows which kernels allocate.
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace {

using namespace graspdb;

enum class Model { point8, soft8, point16 };

const char* model_name(Model m) {
  return m == Model::point8 ? "point8" : m == Model::soft8 ? "soft8" : "point16";
}

// Draws in a fixed order, so the list is the same whatever the compiler.
Vec3 gaussian3(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = gauss(rng);
  return v;
}

std::vector<Contact> sphere_grasp(std::mt19937_64& rng, int contacts, double mu) {
  std::vector<Contact> out;
  for (int i = 0; i < contacts; ++i) {
    const Vec3 p = gaussian3(rng).normalized();
    out.push_back(make_contact(p, -p + 0.4 * gaussian3(rng), mu));
  }
  return out;
}

std::vector<Wrench> wrenches_of(Model m, const std::vector<Contact>& c) {
  const std::span<const Contact> s(c);
  switch (m) {
    case Model::point8: return contact_wrenches(PointWithFriction<8>{}, s, WrenchFrame{});
    case Model::soft8: return contact_wrenches(SoftFinger<8>{}, s, WrenchFrame{});
    case Model::point16: return contact_wrenches(PointWithFriction<16>{}, s, WrenchFrame{});
  }
  return {};
}

// `count` seeded grasps; closure grasps only, or a mixture as a planner sees them.
std::vector<std::vector<Wrench>> grasps(Model m, int contacts, int count, bool closure_only) {
  std::mt19937_64 rng(1000 + 17 * contacts + static_cast<int>(m));
  std::vector<std::vector<Wrench>> out;
  QualityScratch scratch;
  while (static_cast<int>(out.size()) < count) {
    auto w = wrenches_of(m, sphere_grasp(rng, contacts, 0.5));
    if (!closure_only || is_form_closure(w, scratch)) out.push_back(std::move(w));
  }
  return out;
}

// Times `call(i)` once per iteration on input i mod n and reports median and p90.
template <typename Call>
void timed(benchmark::State& state, std::size_t n, Call&& call) {
  std::vector<double> micros;
  micros.reserve(4096);
  std::size_t i = 0;
  long allocated = 0, calls = 0;
  for (auto _ : state) {
    const long before = allocations.load(std::memory_order_relaxed);
    const auto start = std::chrono::steady_clock::now();
    call(i % n);
    const auto stop = std::chrono::steady_clock::now();
    allocated += allocations.load(std::memory_order_relaxed) - before;
    ++calls;
    if (micros.size() < micros.capacity()) {
      micros.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    }
    ++i;
  }
  std::sort(micros.begin(), micros.end());
  if (!micros.empty()) {
    state.counters["median_us"] = micros[micros.size() / 2];
    state.counters["p90_us"] = micros[micros.size() * 9 / 10];
  }
  state.counters["mallocs_per_call"] = calls > 0 ? static_cast<double>(allocated) / calls : 0.0;
}

void epsilon_fast(benchmark::State& state, Model m, int contacts, bool closure_only) {
  const auto sets = grasps(m, contacts, 256, closure_only);
  QualityScratch scratch;
  for (const auto& w : sets) benchmark::DoNotOptimize(epsilon_quality(w, scratch));
  timed(state, sets.size(),
        [&](std::size_t i) { benchmark::DoNotOptimize(epsilon_quality(sets[i], scratch)); });
}

void epsilon_qhull(benchmark::State& state, Model m, int contacts) {
  const auto sets = grasps(m, contacts, 32, true);
  timed(state, sets.size(),
        [&](std::size_t i) { benchmark::DoNotOptimize(epsilon_quality_qhull(sets[i])); });
}

void volume(benchmark::State& state, Model m, int contacts) {
  const auto sets = grasps(m, contacts, 32, true);
  timed(state, sets.size(),
        [&](std::size_t i) { benchmark::DoNotOptimize(hull_quality(sets[i], true)); });
}

void closure(benchmark::State& state, Model m, int contacts) {
  const auto sets = grasps(m, contacts, 256, false);
  QualityScratch scratch;
  for (const auto& w : sets) benchmark::DoNotOptimize(form_closure(w, scratch));
  timed(state, sets.size(),
        [&](std::size_t i) { benchmark::DoNotOptimize(form_closure(sets[i], scratch)); });
}

void wrench_construction(benchmark::State& state, Model m, int contacts) {
  std::mt19937_64 rng(7);
  std::vector<std::vector<Contact>> sets;
  for (int i = 0; i < 256; ++i) sets.push_back(sphere_grasp(rng, contacts, 0.5));
  std::vector<Wrench> out;
  out.reserve(static_cast<std::size_t>(contacts) * 38);
  timed(state, sets.size(), [&](std::size_t i) {
    out.clear();
    const std::span<const Contact> s(sets[i]);
    if (m == Model::point8) append_wrenches(PointWithFriction<8>{}, s, WrenchFrame{}, out);
    if (m == Model::soft8) append_wrenches(SoftFinger<8>{}, s, WrenchFrame{}, out);
    if (m == Model::point16) append_wrenches(PointWithFriction<16>{}, s, WrenchFrame{}, out);
    benchmark::DoNotOptimize(out.data());
  });
}

// Qhull's hull grows fast with the wrench count: fewer iterations for the big ones.
int hull_iterations(Model m, int contacts) {
  const int wrenches = contacts * (m == Model::soft8 ? 20 : m == Model::point16 ? 16 : 8);
  return wrenches <= 40 ? 60 : wrenches <= 80 ? 20 : wrenches <= 160 ? 6 : 3;
}

const int registered = [] {
  for (const Model m : {Model::point8, Model::soft8, Model::point16}) {
    for (const int k : {3, 4, 5, 8, 16}) {
      const std::string tag = std::string(model_name(m)) + "/" + std::to_string(k) + "contacts";
      benchmark::RegisterBenchmark(("epsilon_fast/" + tag).c_str(), epsilon_fast, m, k, true);
      benchmark::RegisterBenchmark(("epsilon_fast_mixed/" + tag).c_str(), epsilon_fast, m, k,
                                   false);
      benchmark::RegisterBenchmark(("closure/" + tag).c_str(), closure, m, k);
      benchmark::RegisterBenchmark(("epsilon_qhull/" + tag).c_str(), epsilon_qhull, m, k)
          ->Iterations(hull_iterations(m, k))
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("volume/" + tag).c_str(), volume, m, k)
          ->Iterations(hull_iterations(m, k))
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark(("wrenches/" + std::string(model_name(m)) + "/4contacts").c_str(),
                                 wrench_construction, m, 4);
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
