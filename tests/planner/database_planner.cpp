// Algorithm 1 on a small in-memory source whose grasps the eigengrasp planner found.
#include "graspdb/planner/database_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb {
namespace {

using Policy = Barrett<Rubber>;

/// A source of two models: a box (id 1; versions 1.0 and 1.25, ids 11 and 12) and a cylinder
/// (id 2; version 1.0, id 21), each version with the grasps a short eigengrasp run found.
/// Descriptors are hand-made: the box (0, 0, 0), the cylinder (1, 0, 0).
class SmallSource : public ::testing::Test {
 protected:
  static TriMesh box_mesh() { return make_box(Vec3(0.05, 0.07, 0.11)); }

  static void SetUpTestSuite() {
    hand_ = std::make_unique<Hand<Policy>>();
    source_ = std::make_unique<InMemoryGraspSource>();
    box_ = std::make_unique<Object>(box_mesh(), "box");
    const auto add = [&](std::int64_t id, const TriMesh& mesh, Eigen::VectorXd descriptor,
                         Label label, std::vector<double> scales) {
      const Object unit(mesh);
      SourceModel m;
      m.id = id;
      m.name = id == 1 ? "box" : "cylinder";
      m.label = std::move(label);
      m.descriptor = std::move(descriptor);
      m.center_of_mass = unit.center();
      m.principal_axes = principal_axes(mesh).rotation;
      std::vector<TriMesh> meshes;
      for (std::size_t s = 0; s < scales.size(); ++s) {
        meshes.push_back(scaled_about(mesh, scales[s], unit.center()));
        m.scales.push_back({10 * id + static_cast<std::int64_t>(s) + 1, scales[s],
                            Object(meshes.back()).approximate_radius()});
      }
      source_->add_model(m);
      for (std::size_t s = 0; s < scales.size(); ++s) {
        EigengraspPlannerOptions o;
        o.grasps = 4;
        o.time_limit = 300;
        o.seed = 3 + static_cast<std::uint64_t>(s);
        o.polish_options.max_evaluations = 12;
        for (const Grasp& g : plan_eigengrasp(*hand_, Object(meshes[s]), o).grasps) {
          source_->add_grasp(m.scales[s].scaled_model_id, g);
        }
        source_->add_mesh(m.scales[s].scaled_model_id, meshes[s]);
      }
    };
    add(1, box_mesh(), Eigen::Vector3d(0, 0, 0), {"box", "prism"}, {1.0, 1.25});
    add(2, make_cylinder(0.035, 0.12, 32), Eigen::Vector3d(1, 0, 0), {"cylinder"}, {1.0});
  }
  static void TearDownTestSuite() {
    source_.reset();
    box_.reset();
    hand_.reset();
  }

  static NeighbourQuery query_of(const Object& object, Eigen::VectorXd descriptor = Eigen::Vector3d(0, 0, 0)) {
    NeighbourQuery q;
    q.descriptor = std::move(descriptor);
    q.label = {"box", "prism"};
    q.approximate_radius = object.approximate_radius();
    return q;
  }

  static std::unique_ptr<Hand<Policy>> hand_;
  static std::unique_ptr<InMemoryGraspSource> source_;
  static std::unique_ptr<Object> box_;
};
std::unique_ptr<Hand<Policy>> SmallSource::hand_;
std::unique_ptr<InMemoryGraspSource> SmallSource::source_;
std::unique_ptr<Object> SmallSource::box_;

bool same_grasps(const DatabasePlanResult& a, const DatabasePlanResult& b) {
  if (a.grasps.size() != b.grasps.size() || a.transfers != b.transfers) return false;
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    const TransferredGrasp &x = a.grasps[i], &y = b.grasps[i];
    if (x.grasp.epsilon != y.grasp.epsilon || x.grasp.volume != y.grasp.volume ||
        x.grasp.grasp_pose.matrix() != y.grasp.grasp_pose.matrix() ||
        x.grasp.grasp_dofs != y.grasp.grasp_dofs || x.neighbour_id != y.neighbour_id ||
        x.scaled_model_id != y.scaled_model_id || x.source_grasp != y.source_grasp ||
        x.grasp.contacts.size() != y.grasp.contacts.size()) {
      return false;
    }
  }
  return true;
}

TEST_F(SmallSource, TheSourceHoldsFormClosureGraspsOfEveryVersion) {
  for (const std::int64_t id : {11, 12, 21}) {
    const auto grasps = source_->grasps(id, "barrett-rubber");
    EXPECT_GE(grasps.size(), 2u) << id;
    for (const Grasp& g : grasps) EXPECT_GT(g.epsilon, 0.0);
  }
}

TEST_F(SmallSource, OwnNeighbourWithIdentityAlignmentRecoversTheStoredQuality) {
  DatabasePlannerOptions o;
  o.k = 1;
  const auto r = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  ASSERT_EQ(r.neighbours.size(), 1u);
  EXPECT_EQ(r.neighbours[0].id, 1);
  const auto stored = source_->grasps(11, "barrett-rubber");
  const auto stored_larger = source_->grasps(12, "barrett-rubber");
  EXPECT_EQ(r.transfers, static_cast<int>(stored.size() + stored_larger.size()));
  ASSERT_FALSE(r.grasps.empty());
  // The frame of the model is the neighbour's: the alignment is the identity.
  const Pose t = pca_alignment(alignment_frame(*box_), {source_->models()[0].center_of_mass,
                                                        source_->models()[0].principal_axes});
  EXPECT_LT((t.matrix() - Pose::Identity().matrix()).cwiseAbs().maxCoeff(), 1e-12);
  // Pre-grasps of the same version land where they were found. The eigengrasp planner closed
  // them from the pre-grasp itself (its approach moves only for a palm contact), Algorithm 1
  // approaches until any link touches, so a grasp may close a little differently: every one
  // still gives a form-closure grasp, of about the stored quality.
  double best_stored = 0.0, stored_sum = 0.0, transferred_sum = 0.0, best_transferred = 0.0;
  for (const Grasp& g : stored) {
    best_stored = std::max(best_stored, g.epsilon);
    stored_sum += g.epsilon;
  }
  std::set<std::size_t> recovered;
  for (const TransferredGrasp& g : r.grasps) {
    EXPECT_EQ(g.neighbour_name, "box");
    EXPECT_GT(g.grasp.epsilon, 0.0);
    if (g.scaled_model_id != 11) continue;
    EXPECT_EQ(g.source_epsilon, stored[g.source_grasp].epsilon);
    recovered.insert(g.source_grasp);
    transferred_sum += g.grasp.epsilon;
    best_transferred = std::max(best_transferred, g.grasp.epsilon);
  }
  EXPECT_EQ(recovered.size(), stored.size());
  EXPECT_NEAR(best_transferred, best_stored, 0.05 * best_stored);
  EXPECT_GE(transferred_sum, 0.8 * stored_sum);
  for (std::size_t i = 1; i < r.grasps.size(); ++i) {
    EXPECT_GE(r.grasps[i - 1].grasp.epsilon, r.grasps[i].grasp.epsilon);
  }
}

TEST_F(SmallSource, ADamagedCopyStillGetsFormClosureGrasps) {
  // A range-scan hole: the patch of the cylinder's side within 3 cm of a point on it removed.
  TriMesh damaged = make_cylinder(0.035, 0.12, 32);
  const Vec3 hole_centre(0.035, 0.0, 0.02);
  std::vector<Triangle> kept;
  for (std::size_t t = 0; t < damaged.triangles.size(); ++t) {
    const auto c = damaged.corners(t);
    if (((c[0] + c[1] + c[2]) / 3.0 - hole_centre).norm() > 0.03) kept.push_back(damaged.triangles[t]);
  }
  ASSERT_LT(kept.size() + 4, damaged.triangles.size());
  damaged.triangles = kept;
  const Object object(damaged, "damaged cylinder");
  DatabasePlannerOptions o;
  o.k = 2;
  const auto r = plan_from_database(*hand_, object, *source_, query_of(object, Eigen::Vector3d(1, 0, 0)),
                                    ByZernike{}, o);
  EXPECT_EQ(r.neighbours.front().id, 2);
  ASSERT_FALSE(r.grasps.empty());
  for (const TransferredGrasp& g : r.grasps) EXPECT_GT(g.grasp.epsilon, 0.0);
}

TEST_F(SmallSource, TheSameGraspsAtAnyThreadCount) {
  DatabasePlannerOptions o;
  o.k = 2;
  o.threads = 1;
  const auto one = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  o.threads = 2;
  const auto two = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  o.threads = 3;
  const auto three = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  EXPECT_GT(one.transfers, 0);
  EXPECT_TRUE(same_grasps(one, two));
  EXPECT_TRUE(same_grasps(one, three));
}

TEST_F(SmallSource, AllCandidatesTransferEveryGraspFourTimes) {
  DatabasePlannerOptions o;
  o.k = 1;
  const auto pca = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  o.alignment = AlignmentMode::pca_all_candidates;
  const auto all = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  EXPECT_EQ(all.transfers, 4 * pca.transfers);
  EXPECT_GE(all.kept, pca.kept);  // candidate 0 is the PCA alignment itself
  std::set<int> candidates;
  for (const TransferredGrasp& g : all.grasps) candidates.insert(g.alignment_candidate);
  EXPECT_TRUE(candidates.count(0));
}

TEST_F(SmallSource, IcpAlignmentOfAnUnchangedModelStaysTheIdentity) {
  DatabasePlannerOptions o;
  o.k = 1;
  o.alignment = AlignmentMode::pca_icp;
  const auto icp = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  o.alignment = AlignmentMode::pca;
  const auto pca = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  EXPECT_EQ(icp.transfers, pca.transfers);
  ASSERT_FALSE(icp.grasps.empty());
  EXPECT_NEAR(icp.grasps.front().grasp.epsilon, pca.grasps.front().grasp.epsilon, 1e-3);
}

TEST_F(SmallSource, TheCapTakesGraspsAlternatelyFromTheSelectedVersions) {
  DatabasePlannerOptions o;
  o.k = 1;
  o.max_grasps_per_neighbour = 3;
  o.tau = -1.0;  // keep every form-closure grasp
  const auto r = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  EXPECT_EQ(r.transfers, 3);
  for (const TransferredGrasp& g : r.grasps) {
    EXPECT_TRUE((g.scaled_model_id == 11 && g.source_grasp <= 1) || (g.scaled_model_id == 12 && g.source_grasp == 0));
  }
}

TEST_F(SmallSource, MaxResultsKeepsTheBestWithTheirVolumes) {
  DatabasePlannerOptions o;
  o.k = 2;
  const auto all = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  ASSERT_GT(all.grasps.size(), 3u);
  for (const TransferredGrasp& g : all.grasps) EXPECT_GT(g.grasp.volume, 0.0);
  o.max_results = 3;
  o.volume = false;
  const auto best = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  ASSERT_EQ(best.grasps.size(), 3u);
  EXPECT_EQ(best.kept, all.kept);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(best.grasps[i].grasp.epsilon, all.grasps[i].grasp.epsilon);
    EXPECT_EQ(best.grasps[i].grasp.volume, 0.0);
  }
}

TEST_F(SmallSource, ClassNeighboursAndTheExclusionList) {
  DatabasePlannerOptions o;
  o.k = 5;
  const auto by_class = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByClass{}, o);
  ASSERT_EQ(by_class.neighbours.size(), 1u);  // only the box is of class box/prism
  EXPECT_EQ(by_class.neighbours[0].id, 1);
  o.excluded = {1};
  const auto left = plan_from_database(*hand_, *box_, *source_, query_of(*box_), ByZernike{}, o);
  ASSERT_EQ(left.neighbours.size(), 1u);
  EXPECT_EQ(left.neighbours[0].id, 2);
  for (const TransferredGrasp& g : left.grasps) EXPECT_EQ(g.neighbour_id, 2);
}

TEST_F(SmallSource, BadInputGivesAClearError) {
  const NeighbourQuery q = query_of(*box_);
  EXPECT_THROW(plan_from_database(*hand_, *box_, InMemoryGraspSource{}, q, ByZernike{}), Error);
  DatabasePlannerOptions o;
  o.k = 0;
  EXPECT_THROW(plan_from_database(*hand_, *box_, *source_, q, ByZernike{}, o), Error);
  o = {};
  o.tau = std::nan("");
  EXPECT_THROW(plan_from_database(*hand_, *box_, *source_, q, ByZernike{}, o), Error);
  NeighbourQuery no_radius = q;
  no_radius.approximate_radius = 0.0;
  EXPECT_THROW(plan_from_database(*hand_, *box_, *source_, no_radius, ByZernike{}), Error);

  // A grasp of another hand stored under this hand's name, and a NaN pose.
  const auto with_grasp = [&](const Grasp& g) {
    InMemoryGraspSource s;
    s.add_model(source_->models()[0]);
    s.add_grasp(11, g);
    return s;
  };
  Grasp g = source_->grasps(11, "barrett-rubber").front();
  Grasp other = g;
  other.hand = "human";
  InMemoryGraspSource wrong;
  wrong.add_model(source_->models()[0]);
  wrong.add_grasp(11, other);
  // InMemoryGraspSource files it under "human": ask a source that mislabels it.
  struct Mislabelled {
    const InMemoryGraspSource* inner;
    std::span<const SourceModel> models() const { return inner->models(); }
    std::vector<Grasp> grasps(std::int64_t id, const std::string&) const { return inner->grasps(id, "human"); }
  };
  try {
    plan_from_database(*hand_, *box_, Mislabelled{&wrong}, q, ByZernike{});
    ADD_FAILURE() << "no error for a grasp of another hand";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("human"), std::string::npos) << e.what();
  }
  Grasp nan_pose = g;
  nan_pose.pregrasp_pose.translation().x() = std::nan("");
  EXPECT_THROW(plan_from_database(*hand_, *box_, with_grasp(nan_pose), q, ByZernike{}), Error);
  Grasp short_dofs = g;
  short_dofs.pregrasp_dofs.pop_back();
  EXPECT_THROW(plan_from_database(*hand_, *box_, with_grasp(short_dofs), q, ByZernike{}), Error);
  // ICP needs geometry: a source without mesh() cannot do it.
  DatabasePlannerOptions icp;
  icp.alignment = AlignmentMode::pca_icp;
  EXPECT_THROW(plan_from_database(*hand_, *box_, Mislabelled{source_.get()}, q, ByZernike{}, icp), Error);
}

}  // namespace
}  // namespace graspdb
