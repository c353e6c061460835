// Specification of the posed grasp mesh (exchange/posed_hand_mesh.hpp): the object's mesh
// unchanged, then every link of the hand tessellated and placed by forward kinematics at the
// grasp, so the mesh's bounding box holds the object and every fingertip; it writes and reads
// back through OBJ and PLY unchanged.

#include <gtest/gtest.h>

#include <algorithm>
#include <span>
#include <string>
#include <variant>

#include "exchange/real_grasp.hpp"
#include "graspdb/exchange/posed_hand_mesh.hpp"
#include "graspdb/geometry/aabb.hpp"
#include "graspdb/geometry/io/obj.hpp"
#include "graspdb/geometry/io/ply.hpp"
#include "graspdb/geometry/shape_mesh.hpp"
#include "graspdb/hand/hand_state.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

Aabb bounds_of(const TriMesh& mesh, std::size_t first = 0, std::size_t last = ~std::size_t{0}) {
  Aabb box;
  for (std::size_t i = first; i < std::min(last, mesh.vertices.size()); ++i) box.extend(mesh.vertices[i]);
  return box;
}

bool holds(const Aabb& box, const Vec3& p, double slack = 1e-12) {
  return (p.array() >= box.lo.array() - slack).all() && (p.array() <= box.hi.array() + slack).all();
}

TEST(PosedHandMesh, HoldsTheObjectAndEveryFingertipOfARealGrasp) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  const Grasp g = test::exchange_grasp();
  ASSERT_GT(g.epsilon, 0.0) << "the real grasp is a form-closure grasp";
  const TriMesh& object = test::exchange_sphere().mesh();
  const HandShapeMeshes meshes(hand);
  const TriMesh scene = grasp_scene_mesh(object, meshes, hand, g, "test");
  const Aabb box = bounds_of(scene);
  const Aabb object_box = bounds_of(object);
  EXPECT_TRUE(holds(box, object_box.lo) && holds(box, object_box.hi));
  // The object comes first, unchanged.
  for (std::size_t i = 0; i < object.vertices.size(); ++i) ASSERT_EQ(scene.vertices[i], object.vertices[i]);
  for (std::size_t t = 0; t < object.triangles.size(); ++t) ASSERT_EQ(scene.triangles[t], object.triangles[t]);
  // The hand's part holds each fingertip at the grasp, and each lies near the ball's surface.
  HandState<test::ExchangeHand> state;
  state.pose = g.grasp_pose;
  for (int j = 0; j < 8; ++j) state.joints[j] = g.grasp_joints[static_cast<std::size_t>(j)];
  Hand<test::ExchangeHand>::LinkPoses links;
  hand.forward_kinematics(state.joints, links);
  const Pose palm = palm_pose(hand, state);
  const Aabb hand_box = bounds_of(scene, object.vertices.size());
  for (int c = 0; c < Hand<test::ExchangeHand>::chain_count; ++c) {
    const Vec3 tip = palm * links[static_cast<std::size_t>(hand.chain_tip(c))] * hand.fingertip(c);
    EXPECT_TRUE(holds(hand_box, tip)) << "fingertip " << c << " at " << tip.transpose();
    EXPECT_LT(tip.norm(), 0.04 + 0.03) << "fingertip " << c;
  }
  // The Barrett's 29 boxes are drawn as 8 corners and 12 triangles each, its 4 cylinders as
  // shape_mesh facets them.
  std::size_t vertices = 0, triangles = 0, boxes = 0;
  for (const PlacedShape& s : hand.shapes()) {
    const TriMesh drawn = shape_mesh(s.shape, 2);
    if (std::holds_alternative<Box>(s.shape)) {
      ++boxes;
      EXPECT_EQ(drawn.vertices.size(), 8u);
      EXPECT_EQ(drawn.triangles.size(), 12u);
    }
    vertices += drawn.vertices.size();
    triangles += drawn.triangles.size();
  }
  EXPECT_EQ(boxes, 29u);
  EXPECT_EQ(hand.shapes().size(), 33u);
  EXPECT_EQ(scene.vertices.size(), object.vertices.size() + vertices);
  EXPECT_EQ(scene.triangles.size(), object.triangles.size() + triangles);
  // The palm's round body is 90 mm across: the posed mesh is in metres.
  EXPECT_NEAR(hand_box.size().maxCoeff(), 0.2, 0.1);
}

TEST(PosedHandMesh, PlacesEachLinkWhereForwardKinematicsPutsIt) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  const HandShapeMeshes meshes(hand);
  Pose palm = Pose::Identity();
  palm.translation() = Vec3(1.0, 2.0, 3.0);
  const auto joints = hand.joint_values(hand.eigengrasp_origin());
  const TriMesh posed = meshes.posed(joints, palm);
  Hand<test::ExchangeHand>::LinkPoses links;
  hand.forward_kinematics(joints, links);
  std::size_t first = 0;
  for (int s = 0; s < static_cast<int>(hand.shapes().size()); ++s) {
    const PlacedShape& shape = hand.shapes()[static_cast<std::size_t>(s)];
    const Pose at = palm * links[static_cast<std::size_t>(hand.shape_link(s))] * shape.offset;
    const Aabb expected = world_bounds(shape.shape, at);
    const std::size_t count = shape_mesh(shape.shape, 2).vertices.size();
    const Aabb got = bounds_of(posed, first, first + count);
    first += count;
    if (std::holds_alternative<Box>(shape.shape)) {
      // A box's corners are drawn exactly.
      EXPECT_LT((got.lo - expected.lo).cwiseAbs().maxCoeff(), 1e-12) << "shape " << s;
      EXPECT_LT((got.hi - expected.hi).cwiseAbs().maxCoeff(), 1e-12) << "shape " << s;
    } else {
      // A faceted cylinder is inscribed in the cylinder.
      EXPECT_TRUE(holds(expected, got.lo) && holds(expected, got.hi)) << "shape " << s;
    }
  }
  EXPECT_EQ(first, posed.vertices.size());
}

TEST(PosedHandMesh, WritesAndReadsBackThroughObjAndPly) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  const TriMesh scene =
      grasp_scene_mesh(test::exchange_sphere().mesh(), HandShapeMeshes(hand), hand, test::exchange_grasp(), "test");
  const std::string obj = format_obj(scene);
  const TriMesh from_obj = parse_obj(std::span<const char>(obj.data(), obj.size()), "scene.obj");
  EXPECT_EQ(from_obj.vertices, scene.vertices);
  EXPECT_EQ(from_obj.triangles, scene.triangles);
  const std::string ply = format_ply(scene);
  const TriMesh from_ply = parse_ply(std::span<const char>(ply.data(), ply.size()), "scene.ply");
  EXPECT_EQ(from_ply.vertices, scene.vertices);
}

TEST(PosedHandMesh, RefusesAGraspOfAnotherHandSize) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  Grasp g = test::exchange_grasp();
  g.grasp_joints.resize(20);
  EXPECT_EQ(test::error_message([&] {
              grasp_scene_mesh(test::exchange_sphere().mesh(), HandShapeMeshes(hand), hand, g, "r.json grasps.0");
            }),
            "r.json grasps.0: grasp.joint_values: has 20 values, hand 'barrett-rubber' has 8");
}

}  // namespace
}  // namespace graspdb
