#pragma once
/// \file
/// The runtime names of the hands (command line, database rows) mapped to their compile-time
/// instantiations, in one place: the built-in `barrett-metal`, `barrett-rubber`, `human` (and
/// `human-cgdb`, the human hand with the CGDB's eigengrasp set), then a program's own hands. `with_hand(name, f)` calls
/// `f(hand)` with the shared, immutable `Hand<H>` of that name, so code written once as a
/// generic lambda runs for any hand.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "graspdb/core/error.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/human.hpp"

// A program's own hands (generated from URDF files by CMake's graspdb_add_hand, or written by
// hand) join the registry through a header that defines GRASPDB_USER_HANDS(X) as their list,
// `X(MyHand) X(OtherHand)`, named by the macro GRASPDB_USER_HANDS_HEADER. CMake's
// graspdb_add_cli and graspdb_add_precompiled_hands(... HANDS ...) write that header and define
// the macro for every file of the program: all of them must see the same list.
#ifdef GRASPDB_USER_HANDS_HEADER
#include GRASPDB_USER_HANDS_HEADER
#endif
#ifndef GRASPDB_USER_HANDS
#define GRASPDB_USER_HANDS(X)
#endif

namespace graspdb {

/// The hand policies graspdb defines, in registry order. `X(H)` is applied to each policy
/// type `H`.
#define GRASPDB_BUILTIN_HANDS(X) X(Barrett<Metal>) X(Barrett<Rubber>) X(Human) X(HumanCgdb)

/// The registered hand policies, in registry order: the built-in hands, then the program's
/// own. with_hand(), hand_names and the precompiled hands (<graspdb/precompiled_hands.hpp>,
/// CMake's graspdb_add_precompiled_hands) all expand it.
#define GRASPDB_REGISTERED_HANDS(X) GRASPDB_BUILTIN_HANDS(X) GRASPDB_USER_HANDS(X)

namespace detail {
template <HandModel... H>
struct HandList {
  static constexpr std::size_t size = sizeof...(H);
  static constexpr std::array<std::string_view, size> names{H::name...};
};
template <class... H>
struct HandListAfterFirst;
template <class First, HandModel... H>
struct HandListAfterFirst<First, H...> {
  using type = HandList<H...>;
};
template <std::size_t I, class List>
struct HandAt;
template <std::size_t I, HandModel First, HandModel... Rest>
struct HandAt<I, HandList<First, Rest...>> : HandAt<I - 1, HandList<Rest...>> {};
template <HandModel First, HandModel... Rest>
struct HandAt<0, HandList<First, Rest...>> {
  using type = First;
};
#define GRASPDB_DETAIL_LIST_ITEM(H) , H
}  // namespace detail

/// The registered hand policies as a type list (`HandList<H...>`).
using RegisteredHands =
    detail::HandListAfterFirst<void GRASPDB_REGISTERED_HANDS(GRASPDB_DETAIL_LIST_ITEM)>::type;
#undef GRASPDB_DETAIL_LIST_ITEM

/// The known hand names, in registry order.
inline constexpr std::array<std::string_view, RegisteredHands::size> hand_names =
    RegisteredHands::names;

#define GRASPDB_DETAIL_NAME_ITEM(H) H::name,
/// The built-in hands' names: a program's own hands may take any other name.
inline constexpr std::string_view builtin_hand_names[] = {GRASPDB_BUILTIN_HANDS(GRASPDB_DETAIL_NAME_ITEM)};
#undef GRASPDB_DETAIL_NAME_ITEM

/// The one `Hand<H>` of each policy, built on first use (thread-safe) and shared.
template <HandModel H>
const Hand<H>& shared_hand() {
  static const Hand<H> hand;
  return hand;
}

namespace detail {
template <class F, HandModel First, HandModel... Rest>
decltype(auto) with_hand_among(HandList<First, Rest...>, std::string_view name, F&& f) {
  if (name == First::name) return std::forward<F>(f)(shared_hand<First>());
  if constexpr (sizeof...(Rest) > 0) {
    return with_hand_among(HandList<Rest...>{}, name, std::forward<F>(f));
  } else {
    std::string known;
    for (const std::string_view n : hand_names) known += (known.empty() ? "" : ", ") + std::string(n);
    throw Error("hand '" + std::string(name) + "'", "name", "unknown hand; known hands: " + known);
  }
}
}  // namespace detail

/// Calls `f(shared_hand<H>())` for the hand named `name` and returns its result (the same
/// type for every hand). Throws `Error` naming the unknown hand and listing the known ones.
template <class F>
decltype(auto) with_hand(std::string_view name, F&& f) {
  return detail::with_hand_among(RegisteredHands{}, name, std::forward<F>(f));
}

/// Whether `name` is a known hand.
inline bool is_hand_name(std::string_view name) noexcept {
  for (const std::string_view n : hand_names) {
    if (n == name) return true;
  }
  return false;
}

}  // namespace graspdb
