#pragma once
// Shared fixtures of the hand tests: placements and checks every hand's tests use.

#include <gtest/gtest.h>

#include <numbers>
#include <span>

#include "graspdb/collision/closest_point.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/hand_state.hpp"

namespace graspdb::test {

/// The approach frame at `position`, its z axis (the approach direction) along `direction`.
inline Pose approach_pose(const Vec3& position, const Vec3& direction) {
  Pose pose = Pose::Identity();
  pose.linear() = Quat::FromTwoVectors(Vec3::UnitZ(), direction.normalized()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

/// Every contact lies on the object's surface (within `tolerance` m) and names a real link.
template <HandModel H>
void expect_contacts_on_surface(const Hand<H>& hand, const Object& object,
                                std::span<const Contact> contacts, double tolerance = 1e-6) {
  for (const Contact& c : contacts) {
    const auto surface = closest_point(object.tree(), c.point);
    ASSERT_TRUE(surface.has_value());
    EXPECT_LT(surface->distance, tolerance) << "contact on link " << c.link;
    EXPECT_GE(c.link, 0);
    EXPECT_LT(c.link, Hand<H>::link_count);
    EXPECT_EQ(c.mu, hand.link(c.link).mu);
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
  }
}

}  // namespace graspdb::test
