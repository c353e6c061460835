// The leave-one-out experiment over a small in-memory source.
#include "graspdb/planner/leave_one_out.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb {
namespace {

using Policy = Barrett<Rubber>;

/// Three models (two boxes of class "box" and a cylinder), each at scale 1 only, with the
/// grasps of a short eigengrasp run; descriptors hand-made.
class ThreeModels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    hand_ = std::make_unique<Hand<Policy>>();
    source_ = std::make_unique<InMemoryGraspSource>();
    const auto add = [&](std::int64_t id, const TriMesh& mesh, double descriptor, std::string cls) {
      const Object unit(mesh);
      SourceModel m;
      m.id = id;
      m.name = cls + std::to_string(id);
      m.label = {cls, "primitive"};
      m.descriptor = Eigen::Vector2d(descriptor, 0);
      m.center_of_mass = unit.center();
      m.principal_axes = principal_axes(mesh).rotation;
      m.scales.push_back({10 * id, 1.0, unit.approximate_radius()});
      source_->add_model(m);
      EigengraspPlannerOptions o;
      o.grasps = 3;
      o.seed = static_cast<std::uint64_t>(id);
      o.polish = false;
      for (const Grasp& g : plan_eigengrasp(*hand_, unit, o).grasps) source_->add_grasp(10 * id, g);
      source_->add_mesh(10 * id, mesh);
    };
    add(1, make_box(Vec3(0.05, 0.07, 0.11)), 0.0, "box");
    add(2, make_box(Vec3(0.055, 0.065, 0.1)), 0.1, "box");
    add(3, make_cylinder(0.035, 0.12, 32), 1.0, "cylinder");
  }
  static void TearDownTestSuite() {
    source_.reset();
    hand_.reset();
  }
  static LeaveOneOutOptions options() {
    LeaveOneOutOptions o;
    o.planner.k = 1;
    o.planner.volume = false;
    o.ranks = 6;
    o.seed = 4;
    o.eigengrasp_seconds = 0.0;
    return o;
  }
  static std::unique_ptr<Hand<Policy>> hand_;
  static std::unique_ptr<InMemoryGraspSource> source_;
};
std::unique_ptr<Hand<Policy>> ThreeModels::hand_;
std::unique_ptr<InMemoryGraspSource> ThreeModels::source_;

TEST_F(ThreeModels, CurvesAreTheMeanOfTheNthBestWithMissingGraspsAsZero) {
  const LeaveOneOutResult r = leave_one_out(*hand_, *source_, options());
  ASSERT_EQ(r.methods.size(), 3u);
  EXPECT_EQ(r.methods[0].name, "zernike");
  EXPECT_EQ(r.methods[1].name, "class");
  EXPECT_EQ(r.methods[2].name, "unordered");
  ASSERT_EQ(r.models.size(), 3u);
  for (std::size_t m = 0; m < 3; ++m) {
    ASSERT_EQ(r.methods[m].mean_epsilon.size(), 6u);
    for (std::size_t n = 0; n < 6; ++n) {
      double sum = 0.0;
      for (const HeldOutModel& h : r.models) sum += n < h.epsilons[m].size() ? h.epsilons[m][n] : 0.0;
      EXPECT_NEAR(r.methods[m].mean_epsilon[n], sum / 3.0, 1e-15);
      if (n > 0) {
        EXPECT_LE(r.methods[m].mean_epsilon[n], r.methods[m].mean_epsilon[n - 1]);
      }
    }
  }
  EXPECT_GT(r.methods[0].mean_epsilon[0], 0.0);
  for (const HeldOutModel& h : r.models) {
    for (std::size_t m = 0; m < 3; ++m) EXPECT_GE(h.seconds[m], 0.0);
  }
}

TEST_F(ThreeModels, IsDeterministicBySeed) {
  const LeaveOneOutResult a = leave_one_out(*hand_, *source_, options());
  const LeaveOneOutResult b = leave_one_out(*hand_, *source_, options());
  ASSERT_EQ(a.models.size(), b.models.size());
  for (std::size_t i = 0; i < a.models.size(); ++i) EXPECT_EQ(a.models[i].epsilons, b.models[i].epsilons);
}

TEST_F(ThreeModels, TheHeldOutModelNeverLendsItsOwnGrasps) {
  // A source of one model: leaving it out leaves no neighbour, so every curve is zero.
  InMemoryGraspSource one;
  one.add_model(source_->models()[0]);
  for (const Grasp& g : source_->grasps(10, "barrett-rubber")) one.add_grasp(10, g);
  one.add_mesh(10, source_->mesh(10));
  const LeaveOneOutResult r = leave_one_out(*hand_, one, options());
  ASSERT_EQ(r.models.size(), 1u);
  for (const MethodSummary& m : r.methods) {
    for (const double e : m.mean_epsilon) EXPECT_EQ(e, 0.0);
    EXPECT_EQ(m.mean_grasps, 0.0);
  }
}

TEST_F(ThreeModels, TheEigengraspBaselineIsAFourthMethod) {
  LeaveOneOutOptions o = options();
  o.eigengrasp_seconds = 0.3;
  o.max_models = 1;
  o.eigengrasp.polish = false;
  const LeaveOneOutResult r = leave_one_out(*hand_, *source_, o);
  ASSERT_EQ(r.methods.size(), 4u);
  EXPECT_EQ(r.methods[3].name, "eigengrasp");
  EXPECT_EQ(r.models.size(), 1u);
  EXPECT_EQ(r.methods[3].mean_epsilon.size(), 6u);
  EXPECT_LE(r.models[0].epsilons[3].size(), 6u);
}

TEST_F(ThreeModels, BadInputGivesAClearError) {
  LeaveOneOutOptions o = options();
  o.ranks = 0;
  EXPECT_THROW(leave_one_out(*hand_, *source_, o), Error);
  EXPECT_THROW(leave_one_out(*hand_, InMemoryGraspSource{}, options()), Error);
  o = options();
  o.eigengrasp_seconds = -1.0;
  EXPECT_THROW(leave_one_out(*hand_, *source_, o), Error);
}

}  // namespace
}  // namespace graspdb
