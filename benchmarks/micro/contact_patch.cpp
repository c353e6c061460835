// Contact patches: a 20 x 60 mm pad face (a finger pad of the parallel jaw) on a 40 mm cube
// (12 triangles) and on cylinders of radius 20 mm with 64 and 1024 facets, each call at a
// different seeded pose from a list of 1024, 0 to 90 um from the surface. Flush poses are
// tilted up to 0.05 rad, so the patch is often a strip along the lowest edge; tilted poses touch
// with an edge at 0.3 rad, where only the flush test runs.
// BM_Contacts is the nearest-point search alone, BM_ContactsAndPatch the search followed by
// patch_flush_contacts (what find_grasp_contacts does per link shape): the difference is the
// patch's cost.

#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "graspdb/collision/contact_patch.hpp"
#include "graspdb/collision/contacts.hpp"
#include "graspdb/collision/distance.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace {

using namespace graspdb;

using bench::allocations;
using bench::allocations_per_call;

constexpr std::size_t pose_count = 1024;
constexpr double threshold = 1e-4;
// The pad: its -z face (20 x 60 mm) looks at the object.
const Box pad(Vec3(0.03, 0.01, 0.005));

struct Scene {
  AabbTree tree;
  std::vector<Pose> poses;
};

// Object 0: the cube; 1, 2: the cylinders (64, 1024 facets). Flush: tilted up to 0.05 rad;
// else tilted 0.3 rad.
Scene make_scene(int object, bool flush) {
  const double radius = 0.02;
  Scene s{AabbTree(object == 0 ? make_box(Vec3(0.04, 0.04, 0.04))
                               : make_cylinder(radius, 0.08, object == 1 ? 64 : 1024)),
          {}};
  std::mt19937_64 rng(15 + static_cast<unsigned>(object));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t i = 0; i < pose_count; ++i) {
    const double phi = object == 0 ? 0.0 : 3.141592653589793 * unit(rng);
    const Vec3 radial(std::cos(phi), std::sin(phi), 0.0);
    Mat3 r;
    r.col(0) = Vec3::UnitZ();
    r.col(2) = radial;
    r.col(1) = r.col(2).cross(r.col(0));
    const double tilt = flush ? 0.05 * std::abs(unit(rng)) : 0.3;
    r = r * Eigen::AngleAxisd(tilt, Vec3(unit(rng), unit(rng), 0.0).normalized()).toRotationMatrix();
    // Moved in along the radial line until the gap is 0 to 90 um.
    const double gap = 4.5e-5 * (1.0 + unit(rng));
    Pose pose = Pose::Identity();
    pose.linear() = r;
    pose.translation() = 0.05 * radial + Vec3(0.0, 0.0, 0.01 * unit(rng));
    for (int step = 0; step < 8; ++step) {
      const auto nearest = shape_distance(s.tree, pad, pose);
      pose.translation() -= (nearest->distance - gap) * radial;
    }
    s.poses.push_back(pose);
  }
  return s;
}

void run(benchmark::State& state, bool patch, bool flush) {
  const Scene s = make_scene(static_cast<int>(state.range(0)), flush);
  std::vector<MeshContact> contacts;
  ContactPatchScratch scratch;
  std::size_t i = 0, found = 0;
  // One pass to grow the buffers.
  for (const Pose& pose : s.poses) {
    find_contacts(s.tree, pad, pose, threshold, contacts);
    patch_flush_contacts(s.tree, pad, pose, threshold, contacts, scratch);
  }
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    const Pose& pose = s.poses[i++ % pose_count];
    find_contacts(s.tree, pad, pose, threshold, contacts);
    if (patch) patch_flush_contacts(s.tree, pad, pose, threshold, contacts, scratch);
    found += contacts.size();
    benchmark::DoNotOptimize(contacts.data());
  }
  state.counters["allocs"] = allocations_per_call(state, before);
  state.counters["contacts"] = double(found) / double(state.iterations());
}

void objects(benchmark::internal::Benchmark* b) {
  b->Arg(0)->Arg(1)->Arg(2)->ArgName("object")->Unit(benchmark::kMicrosecond);
}

void BM_Contacts_Flush(benchmark::State& state) { run(state, false, true); }
BENCHMARK(BM_Contacts_Flush)->Apply(objects);

void BM_ContactsAndPatch_Flush(benchmark::State& state) { run(state, true, true); }
BENCHMARK(BM_ContactsAndPatch_Flush)->Apply(objects);

void BM_Contacts_Tilted(benchmark::State& state) { run(state, false, false); }
BENCHMARK(BM_Contacts_Tilted)->Apply(objects);

void BM_ContactsAndPatch_Tilted(benchmark::State& state) { run(state, true, false); }
BENCHMARK(BM_ContactsAndPatch_Tilted)->Apply(objects);

}  // namespace

BENCHMARK_MAIN();
