#include "graspdb/hand/registry.hpp"

#include <gtest/gtest.h>

#include <string>

#include "graspdb/precompiled_hands.hpp"
#include "graspdb/testing/hand_battery.hpp"

namespace graspdb {
namespace {

// Every registered hand passes the hand battery. The hands are the registry's list, so a hand
// registered later is tested without another line.
template <class List>
struct BatteryHands;
template <class... H>
struct BatteryHands<detail::HandList<H...>> {
  using type = ::testing::Types<H...>;
};
INSTANTIATE_TYPED_TEST_SUITE_P(Registered, HandBattery, BatteryHands<RegisteredHands>::type,
                               hand_battery::HandNames);

TEST(HandRegistry, MapsEveryNameToItsHand) {
  for (const std::string_view name : hand_names) {
    EXPECT_TRUE(is_hand_name(name));
    const std::string_view found = with_hand(name, [](const auto& hand) { return hand.name(); });
    EXPECT_EQ(found, name);
  }
  EXPECT_EQ(with_hand("barrett-metal", [](const auto& hand) { return hand.link(1).mu; }), 0.4);
  EXPECT_EQ(with_hand("barrett-rubber", [](const auto& hand) { return hand.link(1).mu; }), 1.0);
  EXPECT_EQ(with_hand("human", [](const auto& hand) { return int(hand.dof); }), 20);
  EXPECT_EQ(&shared_hand<Human>(), &shared_hand<Human>());
}

TEST(HandRegistry, UnknownNameListsTheKnownOnes) {
  EXPECT_FALSE(is_hand_name("shadow"));
  try {
    with_hand("shadow", [](const auto&) { return 0; });
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("shadow"), std::string::npos);
    for (const std::string_view name : hand_names) EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace graspdb
