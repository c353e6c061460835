// Writing a viewer page (exchange/viewer_scene.hpp, viewer_page.hpp): the budget case,
// 15 Barrett grasps on a 16,000-triangle object, as the scene (every hand shape posed twice per
// grasp) and as the whole page with three.js-sized libraries (0.9 MB copied in).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "graspdb/exchange/viewer_page.hpp"
#include "graspdb/exchange/viewer_scene.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace {

using namespace graspdb;
using BenchHand = Barrett<Rubber>;

/// 15 grasps with the fingers at 15 spread closures around a 16,000-triangle torus.
std::vector<Grasp> fifteen_grasps(const Hand<BenchHand>& hand) {
  std::vector<Grasp> out;
  for (int i = 0; i < 15; ++i) {
    Grasp g;
    g.hand = std::string(hand.name());
    g.pregrasp_pose = Pose::Identity();
    g.pregrasp_pose.translation() = Vec3(0.0, 0.0, 0.15 + 0.01 * i);
    const auto open = eigengrasp_to_dofs(hand, Eigen::Vector2d(0.0, -2.0));
    const auto closed = eigengrasp_to_dofs(hand, Eigen::Vector2d(0.1 * i, 1.0));
    g.pregrasp_dofs.assign(open.data(), open.data() + open.size());
    g.grasp_pose = g.pregrasp_pose;
    g.grasp_pose.translation().z() -= 0.05;
    g.grasp_dofs.assign(closed.data(), closed.data() + closed.size());
    const auto joints = hand.joint_values(closed);
    g.grasp_joints.assign(joints.data(), joints.data() + joints.size());
    for (int c = 0; c < 4; ++c) g.contacts.push_back(make_contact(Vec3(0.01 * c, 0.0, 0.03), -Vec3::UnitZ(), 1.0, 2 * c));
    g.epsilon = 0.01 * i;
    g.volume = 0.1 * i;
    out.push_back(g);
  }
  return out;
}

ViewerScene budget_scene() {
  const Hand<BenchHand>& hand = shared_hand<BenchHand>();
  ViewerScene scene;
  scene.title = "budget";
  scene.models.push_back({"torus", make_torus(0.1, 0.03, 100, 80), Vec3::Zero()});
  scene.hands.push_back(viewer_hand(hand));
  ViewerGraspSet set;
  const std::vector<Grasp> grasps = fifteen_grasps(hand);
  for (std::size_t i = 0; i < grasps.size(); ++i) set.grasps.push_back(viewer_grasp(hand, grasps[i], std::to_string(i), "bench"));
  sort_by_epsilon(set.grasps);
  scene.sets.push_back(std::move(set));
  return scene;
}

void BM_ViewerSceneFifteenGrasps(benchmark::State& state) {
  const Hand<BenchHand>& hand = shared_hand<BenchHand>();
  const std::vector<Grasp> grasps = fifteen_grasps(hand);
  for (auto _ : state) {
    std::vector<ViewerGrasp> out;
    for (std::size_t i = 0; i < grasps.size(); ++i) out.push_back(viewer_grasp(hand, grasps[i], "g", "bench"));
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_ViewerSceneFifteenGrasps)->Unit(benchmark::kMicrosecond);

void BM_ViewerPage16kTriangles(benchmark::State& state) {
  const ViewerScene scene = budget_scene();
  const std::string library(900'000, 'x');
  const ViewerAssets assets{{library}, "notice", "viewer();", "body{}"};
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string page = viewer_page_html(scene, assets);
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["page_bytes"] = static_cast<double>(bytes);
  state.counters["triangles"] = static_cast<double>(scene.models[0].mesh.triangles.size());
}
BENCHMARK(BM_ViewerPage16kTriangles)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
