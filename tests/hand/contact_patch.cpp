// Contact patches through the hand layer: the parallel jaw (parallel_jaw.hpp) closed by
// autograsp between its flat pads on a prism whose faces are single triangles (form closure
// only with patches: the nearest points are one per pad), on a cube (the patch's corners,
// a firmer grasp than the nearest points) and on a faceted cylinder (a strip along the edge
// line the pad closes on, end to end).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "hand/parallel_jaw.hpp"
#include "support.hpp"

namespace graspdb {
namespace {

using test_hands::ParallelJaw;

// `mesh` moved to `centre`, in the palm frame (the hand at the identity pose).
Object jaw_object(const TriMesh& mesh, const Vec3& centre) {
  Pose at = Pose::Identity();
  at.translation() = centre;
  return Object(transformed(mesh, at), "between the pads");
}

struct JawGrasp {
  std::vector<Contact> contacts;
  GraspQuality quality;
};

JawGrasp close_jaw(const Object& object, bool patches) {
  const Hand<ParallelJaw> hand;
  HandScratch<ParallelJaw> scratch;
  AutograspOptions options;
  options.contacts.patches = patches;
  const auto start = HandState<ParallelJaw>::at(hand, Pose::Identity(), Hand<ParallelJaw>::Dofs::Zero());
  const auto closed = autograsp(hand, start, object, scratch, options);
  JawGrasp g{{closed.contacts.begin(), closed.contacts.end()}, {}};
  g.quality = hand_grasp_quality(hand, object, g.contacts, scratch);
  test::expect_contacts_on_surface(hand, object, g.contacts);
  return g;
}

int pad_contact_count(const JawGrasp& g, int link) {
  return static_cast<int>(std::count_if(g.contacts.begin(), g.contacts.end(),
                                        [&](const Contact& c) { return c.link == link; }));
}

// A prism standing between the pads, its end faces y = +-20 mm single triangles (x, z) =
// (-30, 5), (120, 5), (-30, 155) mm that hold each pad's whole face.
TriMesh jaw_prism() {
  TriMesh mesh;
  for (const double y : {-0.02, 0.02}) {
    for (const auto& [x, z] : {std::pair{-0.03, 0.005}, {0.12, 0.005}, {-0.03, 0.155}}) mesh.vertices.emplace_back(x, y, z);
  }
  // Vertices 0-2 at y = -20 mm, 3-5 at y = +20 mm; counter-clockwise seen from outside.
  mesh.triangles = {{0, 1, 2}, {3, 5, 4}, {0, 3, 4}, {0, 4, 1}, {0, 2, 5}, {0, 5, 3}, {1, 4, 5}, {1, 5, 2}};
  return mesh;
}

TEST(JawContactPatch, PadsOnSingleTriangleFacesReachFormClosureOnlyWithPatches) {
  // Each pad's face lies inside one triangle: its nearest point there is its only contact,
  // and two opposed point contacts cannot resist a torque about the line through them. The
  // patch is the pad's face: its four corners x = +-10 mm, z = 10 and 70 mm.
  const Object prism(jaw_prism(), "prism");
  const JawGrasp without = close_jaw(prism, false);
  EXPECT_EQ(without.contacts.size(), 2u);
  EXPECT_FALSE(without.quality.form_closure);
  EXPECT_EQ(without.quality.epsilon, 0.0);
  const JawGrasp with = close_jaw(prism, true);
  EXPECT_TRUE(with.quality.form_closure);
  EXPECT_GT(with.quality.epsilon, 0.0);
  for (const int pad : {ParallelJaw::left_pad, ParallelJaw::right_pad}) EXPECT_EQ(pad_contact_count(with, pad), 4) << pad;
  for (const Contact& c : with.contacts) {
    const double side = c.link == ParallelJaw::left_pad ? 1.0 : -1.0;
    EXPECT_NEAR(std::abs(c.point.x()), 0.01, 1e-9);
    EXPECT_NEAR(c.point.y(), 0.02 * side, 1e-12);
    EXPECT_TRUE(std::abs(c.point.z() - 0.01) < 1e-9 || std::abs(c.point.z() - 0.07) < 1e-9) << c.point.z();
    EXPECT_LT((c.normal + side * Vec3::UnitY()).norm(), 1e-12);
  }
}

TEST(JawContactPatch, CubeContactsAreThePatchCornersAndHoldFirmer) {
  // A 40 mm cube at height 40 mm: each 20 mm wide pad (z from 10 to 70 mm) overhangs the
  // cube's face, whose top and bottom edges alone already give the nearest-point contacts
  // form closure. The patch is the rectangle x in [-10, 10] mm, z in [20, 60] mm on each
  // face y = +-20 mm, the edges' points on its rim are absorbed, and the grasp is firmer.
  const Object cube = jaw_object(make_box(Vec3(0.04, 0.04, 0.04)), Vec3(0.0, 0.0, 0.04));
  const JawGrasp with = close_jaw(cube, true);
  EXPECT_TRUE(with.quality.form_closure);
  for (const int pad : {ParallelJaw::left_pad, ParallelJaw::right_pad}) EXPECT_EQ(pad_contact_count(with, pad), 4) << pad;
  for (const Contact& c : with.contacts) {
    const double side = c.link == ParallelJaw::left_pad ? 1.0 : -1.0;
    EXPECT_NEAR(std::abs(c.point.x()), 0.01, 1e-9);
    EXPECT_NEAR(c.point.y(), 0.02 * side, 1e-12);
    EXPECT_TRUE(std::abs(c.point.z() - 0.02) < 1e-9 || std::abs(c.point.z() - 0.06) < 1e-9) << c.point.z();
    EXPECT_LT((c.normal + side * Vec3::UnitY()).norm(), 1e-12);
  }
  const JawGrasp without = close_jaw(cube, false);
  EXPECT_TRUE(without.quality.form_closure);
  EXPECT_GT(with.quality.epsilon, without.quality.epsilon);
}

TEST(JawContactPatch, PadsOnAFacetedCylindersEdgeLinesTouchAlongTheirLength) {
  // A 64-facet cylinder of radius 20 mm standing between the pads (z from 20 to 60 mm): a
  // vertex of its polygon lies on each pad's centre line, so each pad closes on an edge line
  // between two facets tilted pi / 64 from it; its patch is a strip along that line, about
  // 2 mm wide, from the cylinder's bottom to its top (corners closer than 3 mm merged).
  const Object cylinder = jaw_object(make_cylinder(0.02, 0.04, 64), Vec3(0.0, 0.0, 0.04));
  const JawGrasp with = close_jaw(cylinder, true);
  EXPECT_TRUE(with.quality.form_closure);
  EXPECT_GT(with.quality.epsilon, 0.0);
  for (const int pad : {ParallelJaw::left_pad, ParallelJaw::right_pad}) {
    EXPECT_GE(pad_contact_count(with, pad), 2) << pad;
    double low = 1.0, high = -1.0;
    for (const Contact& c : with.contacts) {
      if (c.link != pad) continue;
      EXPECT_LT(std::abs(c.point.x()), 3e-3);
      EXPECT_LT(std::abs(c.normal.x()), std::sin(std::numbers::pi / 64) + 1e-9);
      low = std::min(low, c.point.z());
      high = std::max(high, c.point.z());
    }
    EXPECT_NEAR(low, 0.02, 1e-9);
    EXPECT_NEAR(high, 0.06, 1e-9);
  }
}

}  // namespace
}  // namespace graspdb
