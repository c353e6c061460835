#pragma once
/// \file
/// The runtime names of the hands (command line, database rows) mapped to their compile-time
/// instantiations, in one place: `barrett-metal`, `barrett-rubber`, `human` (and
/// `human-cgdb`, the human hand with the CGDB's eigengrasp set). `with_hand(name, f)` calls
/// `f(hand)` with the shared, immutable `Hand<H>` of that name, so code written once as a
/// generic lambda runs for any hand.

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "graspdb/core/error.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/human.hpp"

namespace graspdb {

/// The known hand names, in registry order.
inline constexpr std::array<std::string_view, 4> hand_names{
    Barrett<Metal>::name, Barrett<Rubber>::name, Human::name, HumanCgdb::name};

/// The one `Hand<H>` of each policy, built on first use (thread-safe) and shared.
template <HandModel H>
const Hand<H>& shared_hand() {
  static const Hand<H> hand;
  return hand;
}

/// Calls `f(shared_hand<H>())` for the hand named `name` and returns its result (the same
/// type for every hand). Throws `Error` naming the unknown hand and listing the known ones.
template <class F>
decltype(auto) with_hand(std::string_view name, F&& f) {
  if (name == Barrett<Metal>::name) return std::forward<F>(f)(shared_hand<Barrett<Metal>>());
  if (name == Barrett<Rubber>::name) return std::forward<F>(f)(shared_hand<Barrett<Rubber>>());
  if (name == Human::name) return std::forward<F>(f)(shared_hand<Human>());
  if (name == HumanCgdb::name) return std::forward<F>(f)(shared_hand<HumanCgdb>());
  std::string known;
  for (const std::string_view n : hand_names) known += (known.empty() ? "" : ", ") + std::string(n);
  throw Error("hand '" + std::string(name) + "'", "name", "unknown hand; known hands: " + known);
}

/// Whether `name` is a known hand.
inline bool is_hand_name(std::string_view name) noexcept {
  for (const std::string_view n : hand_names) {
    if (n == name) return true;
  }
  return false;
}

}  // namespace graspdb
