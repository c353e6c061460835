// One simulated-annealing step over 8 variables (the Barrett search: 6 axis-angle position
// variables, one circular, and 2 eigengrasp amplitudes, with GraspIt!'s ranges and jumps) on
// a cheap quadratic energy, so the figure is the engine's own cost: 8 neighbour draws, the
// acceptance test and the bookkeeping. ANNEAL_DEFAULT, with k put back to K0 every 40000
// steps so the temperatures stay in the planner's range. Plain and target-biased
// neighbours, and a legality test that refuses each proposal with probability 1/2 (its own
// seeded coin: about 2 proposals a step); allocations per step are counted.

#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>
#include <numbers>

#include "graspdb/planner/annealing.hpp"


namespace {

using namespace graspdb;
using bench::allocations;
using Sa = SimulatedAnnealing<8>;
constexpr double pi = std::numbers::pi;

Sa::Variables barrett_variables(double confidence) {
  const double c = confidence;
  return {AnnealingVariable{-250.0, 250.0, 150.0, false, false, c},
          AnnealingVariable{-250.0, 250.0, 150.0, false, false, c},
          AnnealingVariable{-250.0, 350.0, 150.0, false, false, c},
          AnnealingVariable{0.0, pi, pi / 5, false, false, c},
          AnnealingVariable{-pi, pi, pi / 2, true, false, c},
          AnnealingVariable{0.0, pi, pi / 2, false, false, c},
          AnnealingVariable{-4.0, 4.0, 2.0, false, false, c},
          AnnealingVariable{-4.0, 4.0, 2.0, false, false, c}};
}

Sa::State minimum() {
  Sa::State m;
  m << 20.0, -40.0, 100.0, 1.0, 0.5, 2.0, 1.0, -1.0;
  return m;
}

enum class Mode { plain, biased, half_legal };

void BM_AnnealingStep(benchmark::State& state, Mode mode) {
  Sa sa(AnnealingSchedule::graspit_default(), barrett_variables(mode == Mode::biased ? 0.65 : 0),
        Sa::State::Zero(), 2024);
  const Sa::State target = minimum();
  if (mode == Mode::biased) sa.set_target(target);
  auto energy = [&](const Sa::State& x) { return (x - target).squaredNorm() * 1e-2; };
  Rng coin(7);
  auto legal = [&](const Sa::State&) { return mode != Mode::half_legal || coin.uniform() < 0.5; };
  std::int64_t jumps = 0;
  std::int64_t checks = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    const AnnealingStep r = sa.step(energy, legal);
    jumps += r.jumped();
    checks += r.legality_checks;
    if (sa.step_count() >= 70000) sa.reset();
    benchmark::DoNotOptimize(sa.state().data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["allocs"] = static_cast<double>(allocations.load() - before) / n;
  state.counters["jump_rate"] = static_cast<double>(jumps) / n;
  state.counters["proposals"] = static_cast<double>(checks) / n;
}

BENCHMARK_CAPTURE(BM_AnnealingStep, plain, Mode::plain);
BENCHMARK_CAPTURE(BM_AnnealingStep, biased, Mode::biased);
BENCHMARK_CAPTURE(BM_AnnealingStep, half_legal, Mode::half_legal);

// The jump distribution alone, on a spread of temperatures.
void BM_AnnealingJump(benchmark::State& state) {
  Rng rng(5);
  double t = 1e-6;
  for (auto _ : state) {
    benchmark::DoNotOptimize(annealing_jump(rng.uniform(), t));
    t = t < 1.0 ? t * 1.5 : 1e-6;
  }
}
BENCHMARK(BM_AnnealingJump);

}  // namespace

BENCHMARK_MAIN();
