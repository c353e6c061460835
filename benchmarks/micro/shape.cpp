// Shape matching kernels: solid voxelisation (64^3, z rays for a closed mesh and the
// three-axis vote for an open one), the order-20 Zernike descriptor (from a prepared Object,
// from a bare TriMesh including its mass properties, and from a voxel grid alone), building
// the coefficient tables, and k-nearest queries (k = 5) over 7,256 and 100,000 descriptors.
// Meshes are tori of 1k, 10k and 100k triangles; every call takes the next of 8 seeded
// orientations (interleaved inputs), and each call is timed on its own: the counters give
// the median and 90th percentile per call and the malloc calls per call (0: the kernel ran
// allocation-free with reused scratch); cpu_median_us and cpu_p90_us are the same from the
// thread's CPU clock, which other processes on a shared machine do not inflate. Descriptors for the index are perturbed copies of
// 60 real descriptors of random primitives (5 % noise per value), so that their magnitudes,
// and the partial-distance pruning, behave as on real models.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "per_call_timing.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/shape/shape_index.hpp"
#include "graspdb/shape/voxelizer.hpp"
#include "graspdb/shape/zernike.hpp"

namespace {

std::atomic<long> allocations{0};

}  // namespace

// Every heap allocation goes through malloc (operator new, Eigen, std containers).
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace {

using namespace graspdb;

Pose random_pose(Rng& rng) {
  Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  Pose pose = Pose::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return pose;
}

// make_torus(1, 0.3, M, N) has 2 M N triangles.
TriMesh torus_of(int triangles) {
  switch (triangles) {
    case 1000: return make_torus(1.0, 0.3, 25, 20);
    case 10000: return make_torus(1.0, 0.3, 100, 50);
    default: return make_torus(1.0, 0.3, 250, 200);
  }
}

// Eight orientations of the torus, each an Object; `open` drops every 50th triangle.
const std::vector<Object>& objects(int triangles, bool open) {
  static std::vector<std::vector<Object>> cache(6);
  const std::size_t slot = (triangles == 1000 ? 0 : triangles == 10000 ? 1 : 2) + (open ? 3 : 0);
  if (cache[slot].empty()) {
    Rng rng(17);
    for (int i = 0; i < 8; ++i) {
      TriMesh mesh = transformed(torus_of(triangles), random_pose(rng));
      if (open) {
        std::vector<Triangle> kept;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
          if (t % 50 != 13) kept.push_back(mesh.triangles[t]);
        }
        mesh.triangles = std::move(kept);
      }
      cache[slot].emplace_back(std::move(mesh), "torus");
    }
  }
  return cache[slot];
}

void voxelize_object(benchmark::State& state, int triangles, bool open) {
  const auto& list = objects(triangles, open);
  VoxelizerScratch scratch;
  VoxelGrid grid;
  for (const Object& o : list) voxelize(o, {}, scratch, grid);  // grow the buffers
  bench::timed(state, allocations, list.size(), [&](std::size_t i) {
    voxelize(list[i], {}, scratch, grid);
    benchmark::DoNotOptimize(grid.occupied);
  });
  state.counters["voxels"] = static_cast<double>(grid.occupied);
}

void descriptor_object(benchmark::State& state, int triangles, bool open) {
  const auto& list = objects(triangles, open);
  ZernikeScratch scratch;
  ZernikeDescriptor out;
  for (const Object& o : list) zernike_descriptor(o, {}, scratch, out);
  bench::timed(state, allocations, list.size(), [&](std::size_t i) {
    zernike_descriptor(list[i], {}, scratch, out);
    benchmark::DoNotOptimize(out.data());
  });
}

void descriptor_mesh(benchmark::State& state, int triangles) {
  const auto& list = objects(triangles, false);
  ZernikeScratch scratch;
  ZernikeDescriptor out;
  for (const Object& o : list) zernike_descriptor(o.mesh(), {}, scratch, out);
  bench::timed(state, allocations, list.size(), [&](std::size_t i) {
    zernike_descriptor(list[i].mesh(), {}, scratch, out);
    benchmark::DoNotOptimize(out.data());
  });
}

void descriptor_grid(benchmark::State& state) {
  std::vector<VoxelGrid> grids;
  for (const Object& o : objects(10000, false)) grids.push_back(voxelize(o));
  const ZernikeBasis& basis = zernike_basis(20);
  ZernikeScratch scratch;
  ZernikeDescriptor out;
  for (const VoxelGrid& g : grids) zernike_descriptor(g, basis, scratch, out);
  bench::timed(state, allocations, grids.size(), [&](std::size_t i) {
    zernike_descriptor(grids[i], basis, scratch, out);
    benchmark::DoNotOptimize(out.data());
  });
}

void basis_build(benchmark::State& state) {
  bench::timed(state, allocations, 1, [](std::size_t) {
    const ZernikeBasis basis(20);
    benchmark::DoNotOptimize(basis.moment_count());
  });
}

// Real descriptors of random primitives in random poses, then perturbed copies of them.
const std::vector<ZernikeDescriptor>& seeds() {
  static const std::vector<ZernikeDescriptor> out = [] {
    Rng rng(5);
    ZernikeScratch scratch;
    std::vector<ZernikeDescriptor> d;
    for (int i = 0; i < 60; ++i) {
      TriMesh mesh;
      switch (i % 5) {
        case 0: mesh = make_box(Vec3(1.0, rng.uniform(0.3, 1.0), rng.uniform(0.1, 0.5))); break;
        case 1: mesh = make_cylinder(rng.uniform(0.1, 0.6), 1.0, 32); break;
        case 2: mesh = make_torus(1.0, rng.uniform(0.1, 0.6), 48, 24); break;
        case 3: mesh = make_cone(rng.uniform(0.2, 0.8), 1.0, 32); break;
        default: mesh = make_capsule(rng.uniform(0.1, 0.5), 1.0, 24, 6); break;
      }
      d.push_back(zernike_descriptor(transformed(mesh, random_pose(rng)), {}, scratch));
    }
    return d;
  }();
  return out;
}

ZernikeDescriptor perturbed(const ZernikeDescriptor& base, Rng& rng) {
  ZernikeDescriptor d = base;
  for (Eigen::Index i = 0; i < d.size(); ++i) d[i] *= 1.0 + 0.05 * rng.normal();
  return d;
}

void k_nearest(benchmark::State& state, std::size_t models) {
  Rng rng(23);
  ShapeIndex index;
  index.reserve(models);
  const auto& base = seeds();
  for (std::size_t m = 0; m < models; ++m) {
    index.add(static_cast<std::int64_t>(m), perturbed(base[rng.below(base.size())], rng));
  }
  std::vector<ZernikeDescriptor> queries;
  for (int q = 0; q < 64; ++q) queries.push_back(perturbed(base[rng.below(base.size())], rng));
  std::vector<ShapeMatch> out;
  out.reserve(5);
  bench::timed(state, allocations, queries.size(), [&](std::size_t i) {
    index.k_nearest(queries[i], 5, out);
    benchmark::DoNotOptimize(out.data());
  });
  state.counters["models"] = static_cast<double>(models);
}

const int registered = [] {
  for (const int t : {1000, 10000, 100000}) {
    const std::string tag = std::to_string(t / 1000) + "k_triangles";
    benchmark::RegisterBenchmark(("voxelize/closed/" + tag).c_str(), voxelize_object, t, false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("voxelize/open_vote/" + tag).c_str(), voxelize_object, t, true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("descriptor/object/" + tag).c_str(), descriptor_object, t,
                                 false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("descriptor/open_object/" + tag).c_str(), descriptor_object, t,
                                 true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("descriptor/mesh/" + tag).c_str(), descriptor_mesh, t)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("descriptor/grid_only", descriptor_grid)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("basis_build/order20", basis_build)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("k_nearest/k5/7256_models", k_nearest, 7256)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("k_nearest/k5/100000_models", k_nearest, 100000)
      ->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
