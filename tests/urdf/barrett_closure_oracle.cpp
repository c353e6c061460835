// The same pre-grasp closed by the built-in Barrett (barrett.hpp: GraspIt!'s DH rows with the
// breakaway coupling, the URDF's bodies) and by barrett-urdf (the policy generated from the
// BH8-280's URDF, its distal joints closing at a third of the proximal rate by
// barrett-urdf.json): the two hands are placed identically (barrett_link_in_urdf), their
// joints set by barrett_urdf_joint_values, and autograsp must end with nearly the same
// contacts and epsilon. What may differ: the URDF's palm and proximal cylinders are OBJ
// prisms, the built-in's their enclosing cylinders (0.22 mm larger at most), and the URDF
// writes pi/2 as 1.5708.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <graspdb/hands/barrett-urdf.hpp>

#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/urdf/barrett_urdf_map.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb {
namespace {

using BuiltIn = Barrett<Rubber>;

/// The built-in posture `q` (spread, f1, f2, f3) as barrett-urdf's DOFs (named by joint).
Hand<BarrettUrdf>::Dofs urdf_dofs_for(const Hand<BuiltIn>& built_in, const Hand<BarrettUrdf>& urdf,
                                      const Hand<BuiltIn>::Dofs& q) {
  const BarrettJointValues joints = barrett_urdf_joint_values(built_in.joint_values(q));
  Hand<BarrettUrdf>::Dofs dofs = Hand<BarrettUrdf>::Dofs::Zero();
  for (int d = 0; d < Hand<BarrettUrdf>::dof; ++d) {
    for (int j = 0; j < Hand<BuiltIn>::joint_count; ++j) {
      if (built_in.joint(j).name == urdf.dof_spec(d).name) dofs[d] = joints[j];
    }
  }
  return dofs;
}

/// A closed grasp: each touching link's contact centroid, by URDF link name, and epsilon.
struct Closed {
  std::map<std::string, Vec3> centroids;
  double epsilon = 0.0;
};

template <class H>
Closed close(const Hand<H>& hand, const HandState<H>& start, const Object& object,
             const std::array<std::string_view, 9>* urdf_names) {
  HandScratch<H> scratch;
  const AutograspResult<H> result = autograsp(hand, start, object, scratch);
  Closed closed;
  std::map<std::string, int> count;
  for (const Contact& c : result.contacts) {
    const std::string link(urdf_names ? (*urdf_names)[static_cast<std::size_t>(c.link)] : hand.link(c.link).name);
    closed.centroids.try_emplace(link, Vec3::Zero()).first->second += c.point;
    ++count[link];
  }
  for (auto& [link, centroid] : closed.centroids) centroid /= count[link];
  const std::vector<Contact> contacts(result.contacts.begin(), result.contacts.end());
  closed.epsilon = hand_grasp_quality(hand, object, contacts, scratch).epsilon;
  return closed;
}

TEST(BarrettClosureOracle, TheSamePreGraspClosesToNearlyTheSameContactsAndEpsilon) {
  const Hand<BuiltIn>& built_in = shared_hand<BuiltIn>();
  const Hand<BarrettUrdf>& urdf = shared_hand<BarrettUrdf>();
  const Pose built_in_palm_in_urdf = barrett_link_in_urdf(0);
  const std::vector<Object> objects{Object(make_icosphere(0.045, 3), "sphere"),
                                    Object(make_box(Vec3(0.07, 0.05, 0.12)), "box"),
                                    Object(make_cylinder(0.035, 0.15, 48), "cylinder")};
  int closures = 0, compared = 0;
  for (const Object& object : objects) {
    for (const double spread : {0.0, 0.5, std::numbers::pi / 2.0}) {
      for (const double tilt : {0.0, 0.3}) {
        // The palm 8 mm from the object's top, facing down (the approach +z toward -z of the
        // object), tilted about x.
        Pose palm = Pose::Identity();
        palm.linear() = (Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()) *
                         Eigen::AngleAxisd(tilt, Vec3::UnitX()))
                            .toRotationMatrix();
        const double top = object.tree().bounds().hi.z();
        palm.translation() = Vec3(0.0, 0.0, top + 0.008);
        const Hand<BuiltIn>::Dofs q(spread, 0.1, 0.1, 0.1);
        const auto a = HandState<BuiltIn>::at(built_in, palm * built_in.approach_frame(), q);
        const Pose urdf_base = palm * built_in_palm_in_urdf.inverse();
        const auto b = HandState<BarrettUrdf>::at(urdf, urdf_base * urdf.approach_frame(),
                                                  urdf_dofs_for(built_in, urdf, q));
        const Closed x = close(built_in, a, object, &barrett_urdf_link_names);
        const Closed y = close(urdf, b, object, nullptr);
        ++compared;
        closures += x.epsilon > 0.0;
        SCOPED_TRACE(std::string(object.name()) + " spread " + std::to_string(spread) + " tilt " + std::to_string(tilt));
        EXPECT_FALSE(x.centroids.empty());
        // The same links touch, each where the other hand's does: within the 3 mm in which
        // contacts of a link merge (which of two near contacts is kept may differ). On the box
        // a distal link lands flat on a face, and whether its face counts as flush (within
        // 0.1 rad) decides between its patch's corners and one point: the centroid of its
        // contacts moves by up to half the pad, 12 mm.
        const double within = object.name() == "box" ? 12e-3 : 3e-3;
        ASSERT_EQ(x.centroids.size(), y.centroids.size());
        for (const auto& [link, centroid] : x.centroids) {
          ASSERT_TRUE(y.centroids.contains(link)) << link;
          EXPECT_LT((y.centroids.at(link) - centroid).norm(), within) << link;
        }
        EXPECT_NEAR(y.epsilon, x.epsilon, 0.02 + 0.1 * x.epsilon);
      }
    }
  }
  EXPECT_EQ(compared, 18);
  EXPECT_GT(closures, 3) << "too few closures for the comparison to mean much";
}

}  // namespace
}  // namespace graspdb
