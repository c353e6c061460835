// Forward kinematics of both hands: DOFs to joint values to every link's pose in the palm
// frame (Barrett: 4 DOFs, 8 joints, 9 links; human: 20 DOFs, 20 joints, 16 links). Each call
// takes the next of 64 seeded postures drawn uniformly inside the DOF limits, so no call
// repeats its predecessor's work; allocations per call are counted.

#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "graspdb/core/random.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/human.hpp"


namespace {

using namespace graspdb;
using bench::allocations;

template <HandModel H>
void BM_ForwardKinematics(benchmark::State& state) {
  const Hand<H> hand;
  Rng rng(2024);
  std::vector<typename Hand<H>::Dofs> postures(64);
  for (auto& q : postures) {
    for (int d = 0; d < Hand<H>::dof; ++d) q[d] = rng.uniform(hand.lower()[d], hand.upper()[d]);
  }
  typename Hand<H>::LinkPoses poses;
  std::size_t i = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    hand.forward_kinematics(hand.joint_values(postures[i++ % postures.size()]), poses);
    benchmark::DoNotOptimize(poses.data());
    benchmark::ClobberMemory();
  }
  state.counters["allocs"] = double(allocations.load() - before) / double(state.iterations());
  state.counters["links"] = Hand<H>::link_count;
}

BENCHMARK(BM_ForwardKinematics<Barrett<Rubber>>)->Name("BM_ForwardKinematics_Barrett");
BENCHMARK(BM_ForwardKinematics<Human>)->Name("BM_ForwardKinematics_Human");

}  // namespace

BENCHMARK_MAIN();
