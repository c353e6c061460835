#pragma once
/// \file
/// The `ContactModel` policy: how one contact turns into the wrenches that span its
/// (linearised) friction cone. Models: `PointWithFriction<Edges>` (point_with_friction.hpp)
/// and `SoftFinger<Edges>` (soft_finger.hpp). A model of one's own is any copyable type with
/// the members below; it need not derive from anything.

#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>

#include "graspdb/contact/contact.hpp"
#include "graspdb/contact/wrench_frame.hpp"
#include "graspdb/core/types.hpp"

namespace graspdb {

/// A contact model M provides
/// - `M::wrench_count`, the number of wrenches per contact (a compile-time constant);
/// - `M::name`, a short name ("point", "soft") for files and command lines;
/// - `model.wrenches(contact, frame, out)`, noexcept and allocation-free, writing the
///   `wrench_count` wrenches of unit normal force that span the contact's friction cone.
/// The grasp wrench space of a grasp is built from the wrenches of all its contacts.
template <typename M>
concept ContactModel =
    std::copyable<M> &&
    requires(const M& model, const Contact& contact, const WrenchFrame& frame,
             std::span<Wrench, M::wrench_count> out) {
      { M::wrench_count } -> std::convertible_to<std::size_t>;
      { M::name } -> std::convertible_to<std::string_view>;
      { model.wrenches(contact, frame, out) } noexcept;
    };

}  // namespace graspdb
