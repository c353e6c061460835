// Hand kernels for every hand (the Barrett, the human hand with GRASPDB_BENCH_HUMAN, and every
// shipped hand generated from its URDF) on tori of about 1k, 10k and 50k triangles (8 cm across):
// forward kinematics, a full-hand collision check (clear of the object, and touching it),
// approach until contact, autograsp, and whole grasp evaluations (approach + autograsp +
// epsilon). Each call takes the next of 64 seeded placements around the object, so no call
// repeats its predecessor's work. The goals, one core, 10k triangles: collision check
// clear of the object < 5 us, Barrett autograsp < 300 us, human autograsp < 1 ms.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <memory>
#include <numbers>
#include <vector>

#include "graspdb/core/random.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/develop_grasp.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/testing/autograsp_stepped.hpp"
#if __has_include("graspdb/hand/human.hpp")
#include "graspdb/hand/human.hpp"
#include "graspdb/precompiled_hands.hpp"
#define GRASPDB_BENCH_HUMAN 1
#endif

namespace {

using namespace graspdb;

constexpr int placements = 64;

/// A torus of about `triangles` triangles: 4 cm major, 2 cm minor radius.
const Object& torus(int triangles) {
  static std::vector<std::unique_ptr<Object>> cache;
  for (const auto& o : cache) {
    if (static_cast<int>(o->mesh().triangles.size()) / 1000 == triangles / 1000) return *o;
  }
  const int minor = triangles >= 50000 ? 112 : triangles >= 10000 ? 50 : 16;
  const int major = triangles / (2 * minor);
  cache.push_back(std::make_unique<Object>(make_torus(0.04, 0.02, major, minor), "torus"));
  return *cache.back();
}

/// Seeded placements around the object: the approach frame `distance` from the centre,
/// looking at it, with a random roll, and a posture from random amplitudes in [-1.5, 1.5].
template <HandModel H>
std::vector<HandState<H>> around(const Hand<H>& hand, double distance, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<HandState<H>> states;
  while (static_cast<int>(states.size()) < placements) {
    Vec3 d(rng.normal(), rng.normal(), rng.normal());
    if (d.norm() < 1e-6) continue;
    d.normalize();
    Pose pose = Pose::Identity();
    pose.linear() = (Quat::FromTwoVectors(Vec3::UnitZ(), -d) *
                     Quat(Eigen::AngleAxisd(rng.uniform(0.0, 2.0 * std::numbers::pi), Vec3::UnitZ())))
                        .toRotationMatrix();
    pose.translation() = distance * d;
    typename Hand<H>::Amplitudes a;
    for (int e = 0; e < a.size(); ++e) a[e] = rng.uniform(-1.5, 1.5);
    states.push_back(HandState<H>::at(hand, pose, eigengrasp_to_dofs(hand, a)));
  }
  return states;
}

template <HandModel H>
const Hand<H>& hand_of() {
  static const Hand<H> hand;
  return hand;
}

/// Placements approached until contact (those that touch), for the closing benchmarks.
template <HandModel H>
std::vector<HandState<H>> approached(const Object& object) {
  const Hand<H>& hand = hand_of<H>();
  HandScratch<H> scratch;
  std::vector<HandState<H>> out;
  for (const auto& s : around(hand, 0.35, 7)) {
    const auto r = approach_until_contact(hand, s, object, 0.4, scratch);
    if (r.contact && !r.started_in_collision) out.push_back(r.state);
  }
  return out;
}

template <HandModel H>
void BM_ForwardKinematics(benchmark::State& state) {
  const Hand<H>& hand = hand_of<H>();
  const auto states = around(hand, 0.3, 1);
  typename Hand<H>::LinkPoses poses;
  std::size_t i = 0;
  for (auto _ : state) {
    hand.forward_kinematics(states[i++ % states.size()].joints, poses);
    benchmark::DoNotOptimize(poses);
  }
}

template <HandModel H>
void BM_CollisionClear(benchmark::State& state) {
  const Hand<H>& hand = hand_of<H>();
  const Object& object = torus(static_cast<int>(state.range(0)));
  HandScratch<H> scratch;
  const auto states = around(hand, 0.4, 2);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += in_collision(hand, states[i++ % states.size()], object, scratch);
  state.counters["colliding"] = double(hits) / double(state.iterations());
}

template <HandModel H>
void BM_CollisionTouching(benchmark::State& state) {
  const Hand<H>& hand = hand_of<H>();
  const Object& object = torus(static_cast<int>(state.range(0)));
  HandScratch<H> scratch;
  const auto states = approached<H>(object);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += in_collision(hand, states[i++ % states.size()], object, scratch);
  state.counters["colliding"] = double(hits) / double(state.iterations());
}

template <HandModel H>
void BM_Approach(benchmark::State& state) {
  const Hand<H>& hand = hand_of<H>();
  const Object& object = torus(static_cast<int>(state.range(0)));
  HandScratch<H> scratch;
  const auto states = around(hand, 0.35, 3);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(approach_until_contact(hand, states[i++ % states.size()], object, 0.4, scratch));
  }
}

template <HandModel H>
void BM_Autograsp(benchmark::State& state) {
  const Hand<H>& hand = hand_of<H>();
  const Object& object = torus(static_cast<int>(state.range(0)));
  HandScratch<H> scratch;
  const auto states = approached<H>(object);
  std::size_t i = 0, events = 0;
  for (auto _ : state) events += autograsp(hand, states[i++ % states.size()], object, scratch).events;
  state.counters["events"] = double(events) / double(state.iterations());
}

template <HandModel H>
void BM_AutograspStepped(benchmark::State& state) {
  const Hand<H>& hand = hand_of<H>();
  const Object& object = torus(static_cast<int>(state.range(0)));
  HandScratch<H> scratch;
  const auto states = approached<H>(object);
  std::size_t i = 0, steps = 0;
  for (auto _ : state) steps += autograsp_stepped(hand, states[i++ % states.size()], object, scratch).events;
  state.counters["steps"] = double(steps) / double(state.iterations());
}

/// One grasp evaluation as the planners do it (`develop_grasp`): approach, autograsp, epsilon
/// (the fast path, no volume). The counter is evaluations per second on this core.
template <HandModel H>
void BM_GraspEvaluation(benchmark::State& state) {
  const Hand<H>& hand = hand_of<H>();
  const Object& object = torus(static_cast<int>(state.range(0)));
  HandScratch<H> scratch;
  const auto states = around(hand, 0.35, 4);
  DevelopOptions options;
  options.approach_distance = 0.4;
  options.volume = VolumePolicy::skip;
  std::size_t i = 0, closures = 0;
  for (auto _ : state) {
    const auto g = develop_grasp(hand, states[i++ % states.size()], object, scratch, options);
    closures += g.quality.status == QualityStatus::ok;
  }
  state.counters["evaluations_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["form_closure"] = double(closures) / double(state.iterations());
}

#define GRASPDB_HAND_BENCHMARKS(H)                                                               \
  BENCHMARK(BM_ForwardKinematics<H>);                                                            \
  BENCHMARK(BM_CollisionClear<H>)->Arg(1000)->Arg(10000)->Arg(50000);                            \
  BENCHMARK(BM_CollisionTouching<H>)->Arg(1000)->Arg(10000)->Arg(50000);                         \
  BENCHMARK(BM_Approach<H>)->Arg(1000)->Arg(10000)->Arg(50000)->Unit(benchmark::kMicrosecond);   \
  BENCHMARK(BM_Autograsp<H>)->Arg(1000)->Arg(10000)->Arg(50000)->Unit(benchmark::kMicrosecond);  \
  BENCHMARK(BM_AutograspStepped<H>)->Arg(10000)->Unit(benchmark::kMicrosecond);                  \
  BENCHMARK(BM_GraspEvaluation<H>)->Arg(1000)->Arg(10000)->Arg(50000)->Unit(benchmark::kMicrosecond)

GRASPDB_HAND_BENCHMARKS(Barrett<Rubber>);
#ifdef GRASPDB_BENCH_HUMAN
GRASPDB_HAND_BENCHMARKS(Human);
#endif
// The hands generated from URDF files that ship (franka-hand, allegro, leap, barrett-urdf),
// when the build has them (urdfdom): the registry's hands beyond the built-in ones.
#define GRASPDB_GENERATED_HAND_BENCHMARKS(H) GRASPDB_HAND_BENCHMARKS(H);
GRASPDB_USER_HANDS(GRASPDB_GENERATED_HAND_BENCHMARKS)
#undef GRASPDB_GENERATED_HAND_BENCHMARKS

}  // namespace
BENCHMARK_MAIN();
