// Database planner kernels: the alignment frame of a model (surface PCA) and the four PCA
// candidates, ICP refinement (160 samples, up to 15 iterations, best of four starts), one
// transfer of a stored pre-grasp (Algorithm 1's inner loop: back off, open, approach,
// autograsp, epsilon; then, for volume:1, the volume of a kept grasp, which the planner
// computes only for the grasps it returns), and neighbour selection by each policy over 7,256 models
// (the paper's database size; synthetic descriptors, classes and radii). Inputs are
// interleaved (each call takes the next model or grasp); the counters give wall and
// thread-CPU median and p90 per call in microseconds, and allocations per call.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "allocation_counter.hpp"
#include "per_call_timing.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/dataset/object_set.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/planner/database_planner.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace {

using namespace graspdb;
using Policy = Barrett<Rubber>;

/// Eight models of the object set (one per category 8..15: mug to banana) at graspable size.
const std::vector<Object>& models() {
  static const std::vector<Object> objects = [] {
    std::vector<Object> out;
    for (std::uint32_t id = 8; id < 16; ++id) out.emplace_back(generate_model(id, 1).mesh, "m" + std::to_string(id));
    return out;
  }();
  return objects;
}

/// Transfers of a neighbour mug's stored pre-grasps (found by a short eigengrasp run) to
/// another mug, aligned by PCA.
struct TransferFixture {
  Hand<Policy> hand;
  Object target{generate_model(8, 2).mesh, "mug a"};
  std::vector<detail::TransferTask> tasks;
  TransferFixture() {
    const Object neighbour(generate_model(25, 2).mesh, "mug b");  // 25 % 17 == 8: a mug
    EigengraspPlannerOptions o;
    o.grasps = 8;
    o.time_limit = 60;
    o.seed = 5;
    o.polish = false;
    const auto grasps = plan_eigengrasp(hand, neighbour, o).grasps;
    const Pose t = pca_alignment(alignment_frame(target), alignment_frame(neighbour));
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      detail::TransferTask task;
      task.pose = t * grasps[i].pregrasp_pose;
      task.dofs = grasps[i].pregrasp_dofs;
      task.source_grasp = i;
      tasks.push_back(task);
    }
  }
};

void BM_AlignmentFrame(benchmark::State& state) {
  const auto& objects = models();
  bench::timed(state, bench::allocations, objects.size(), [&](std::size_t i) {
    const AlignmentFrame f = alignment_frame(objects[i]);
    benchmark::DoNotOptimize(pca_alignment_candidates(f, alignment_frame(objects[(i + 1) % objects.size()])));
  });
}
BENCHMARK(BM_AlignmentFrame)->Unit(benchmark::kMicrosecond);

void BM_IcpRefine(benchmark::State& state) {
  const auto& objects = models();
  std::vector<AlignmentFrame> frames;
  for (const Object& o : objects) frames.push_back(alignment_frame(o));
  bench::timed(state, bench::allocations, objects.size(), [&](std::size_t i) {
    const std::size_t j = (i + 1) % objects.size();
    const auto starts = pca_alignment_candidates(frames[i], frames[j]);
    benchmark::DoNotOptimize(refine_alignment_icp(objects[j].mesh(), objects[i], starts,
                                                  objects[i].approximate_radius() / objects[j].approximate_radius()));
  });
}
BENCHMARK(BM_IcpRefine)->Unit(benchmark::kMicrosecond);

void BM_TransferOneGrasp(benchmark::State& state) {
  static const TransferFixture fixture;
  HandScratch<Policy> scratch;
  const DatabasePlannerOptions options;
  const bool volume = state.range(0) != 0;
  int kept = 0;
  bench::timed(state, bench::allocations, fixture.tasks.size(), [&](std::size_t i) {
    const auto g = detail::transfer_grasp(fixture.hand, fixture.target, fixture.tasks[i], options, scratch);
    kept += g.has_value();
    // The planner computes the volume of the grasps it returns, after ranking.
    if (g && volume) {
      benchmark::DoNotOptimize(hand_grasp_quality(fixture.hand, fixture.target, g->grasp.contacts, scratch,
                                                  VolumePolicy::if_form_closure));
    }
  });
  state.counters["tasks"] = static_cast<double>(fixture.tasks.size());
  state.counters["kept_fraction"] = static_cast<double>(kept) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TransferOneGrasp)->Arg(1)->Arg(0)->ArgName("volume")->Unit(benchmark::kMicrosecond);

/// 7,256 synthetic models: 121-value descriptors, 17 classes under 5 super-classes, radii
/// 3..8 cm at scale 1 with the four database scales.
const std::vector<SourceModel>& big_source() {
  static const std::vector<SourceModel> source = [] {
    Rng rng(3);
    // Appended rather than `"c" + std::to_string(n)`, which GCC 12 misreads (-Wrestrict).
    const auto named = [](char prefix, std::size_t n) { return std::string(1, prefix).append(std::to_string(n)); };
    std::vector<SourceModel> out(7256);
    for (std::size_t i = 0; i < out.size(); ++i) {
      SourceModel& m = out[i];
      m.id = static_cast<std::int64_t>(i);
      m.label = {named('c', i % 17), named('s', i % 5)};
      m.descriptor.resize(121);
      for (int d = 0; d < 121; ++d) m.descriptor[d] = rng.uniform() / (1.0 + d);
      const double r = rng.uniform(0.03, 0.08);
      for (int s = 0; s < 4; ++s) {
        const double scale = database_scales[static_cast<std::size_t>(s)];
        m.scales.push_back({static_cast<std::int64_t>(4 * i + static_cast<std::size_t>(s)), scale, scale * r});
      }
    }
    return out;
  }();
  return source;
}

template <class P>
void BM_SelectNeighbours(benchmark::State& state) {
  const auto& source = big_source();
  const std::vector<std::int64_t> excluded{0};
  bench::timed(state, bench::allocations, 64, [&](std::size_t i) {
    NeighbourQuery q;
    q.descriptor = source[i * 97].descriptor;
    q.label = source[i * 97].label;
    q.approximate_radius = source[i * 97].scales[1].approximate_radius;
    benchmark::DoNotOptimize(P{}.select(source, q, 5, excluded, i));
  });
}
BENCHMARK(BM_SelectNeighbours<ByZernike>)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectNeighbours<ByClass>)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectNeighbours<Unordered>)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
