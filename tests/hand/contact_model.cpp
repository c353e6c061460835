// Specification of the contact model a hand names: the shipped hands use GraspIt!'s 8-edge
// cones, point contacts with friction and (the human fingertips) soft fingers; `HandModel`
// checks the models; the cone's edge count is the hand's choice; the wrenches of a hand's
// contacts are its models' wrenches, contact by contact; a soft link needs a soft model.

#include <gtest/gtest.h>

#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/contact/soft_finger.hpp"
#include "graspdb/contact/wrenches.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/human.hpp"

namespace graspdb {
namespace {

/// The Barrett hand with another contact model.
template <class Model>
struct BarrettWith : Barrett<Rubber> {
  static constexpr std::string_view name = "barrett-with";
  using contact_model = Model;
};

/// The Barrett hand with soft fingertips (the distal links), and no soft model.
struct SoftTippedBarrett : Barrett<Rubber> {
  static constexpr std::string_view name = "barrett-soft-tips";
  static std::vector<LinkSpec> links() {
    std::vector<LinkSpec> links = Barrett<Rubber>::links();
    for (LinkSpec& l : links) {
      if (l.name.ends_with("distal")) l.contact = LinkContact::soft;
    }
    return links;
  }
};

/// The same with a soft model.
template <class Model>
struct SoftTippedBarrettWith : SoftTippedBarrett {
  using soft_contact_model = Model;
};

const WrenchFrame test_frame{Vec3(0.01, -0.02, 0.03), 0.08};

std::vector<Contact> contacts_on(std::initializer_list<int> links) {
  std::vector<Contact> out;
  double x = 0.0;
  for (const int link : links) {
    x += 0.01;
    out.push_back(make_contact(Vec3(x, 0.02, -0.01), Vec3(-1.0, 0.2, x), 0.7, link));
  }
  return out;
}

TEST(HandContactModel, ShippedHandsUseGraspItsEightEdgeCones) {
  EXPECT_TRUE((std::is_same_v<Barrett<Metal>::contact_model, PointWithFriction<8>>));
  EXPECT_TRUE((std::is_same_v<Barrett<Rubber>::contact_model, PointWithFriction<8>>));
  EXPECT_FALSE(HasSoftContactModel<Barrett<Rubber>>);
  EXPECT_TRUE((std::is_same_v<Human::contact_model, PointWithFriction<8>>));
  EXPECT_TRUE((std::is_same_v<Human::soft_contact_model, SoftFinger<8>>));
  EXPECT_TRUE((std::is_same_v<HumanCgdb::soft_contact_model, SoftFinger<8>>));
}

TEST(HandContactModel, HandModelRefusesAContactModelThatIsNotOne) {
  EXPECT_TRUE(HandModel<BarrettWith<PointWithFriction<6>>>);
  EXPECT_FALSE(HandModel<BarrettWith<double>>);
  EXPECT_TRUE(HandModel<SoftTippedBarrettWith<SoftFinger<8>>>);
  EXPECT_FALSE(HandModel<SoftTippedBarrettWith<int>>);
}

TEST(HandContactModel, TheConeEdgeCountIsTheHands) {
  const Hand<BarrettWith<PointWithFriction<6>>> hand;
  const std::vector<Contact> contacts = contacts_on({0, 2, 3});
  std::vector<Wrench> wrenches;
  grasp_wrenches(hand, contacts, test_frame, wrenches);
  EXPECT_EQ(wrenches.size(), 3u * 6u);
  EXPECT_EQ(wrenches, contact_wrenches(PointWithFriction<6>{}, contacts, test_frame));
}

// Human links 3, 6, 9, 12 and 15 are distal phalanges (skin), 0 the palm, 1 and 13
// proximal phalanges; a contact without a link is a point contact.
TEST(HandContactModel, SoftLinksUseTheSoftModelAndTheOthersThePointModel) {
  const Hand<Human> hand;
  const std::vector<Contact> contacts = contacts_on({0, 3, 1, 15, -1, 13});
  std::vector<Wrench> wrenches;
  grasp_wrenches(hand, contacts, test_frame, wrenches);
  std::vector<Wrench> expected;
  for (const Contact& c : contacts) {
    const std::span<const Contact> one(&c, 1);
    if (c.link == 3 || c.link == 15) {
      append_wrenches(SoftFinger<8>{}, one, test_frame, expected);
    } else {
      append_wrenches(PointWithFriction<8>{}, one, test_frame, expected);
    }
  }
  EXPECT_EQ(wrenches.size(), 4u * 8u + 2u * 20u);
  EXPECT_EQ(wrenches, expected);
}

TEST(HandContactModel, ASoftLinkNeedsASoftModel) {
  try {
    const Hand<SoftTippedBarrett> hand;
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "link 3 'f1_distal'");
    EXPECT_NE(e.reason().find("soft_contact_model"), std::string::npos);
  }
  const Hand<SoftTippedBarrettWith<SoftFinger<4>>> hand;
  std::vector<Wrench> wrenches;
  grasp_wrenches(hand, contacts_on({3, 2}), test_frame, wrenches);
  EXPECT_EQ(wrenches.size(), SoftFinger<4>::wrench_count + 8u);
}

}  // namespace
}  // namespace graspdb
