#pragma once
/// \file
/// The wrenches of a set of contacts under one contact model: the points whose convex hull is
/// the grasp wrench space (quality/wrench_space.hpp).

#include <span>
#include <vector>

#include "graspdb/contact/concepts.hpp"

namespace graspdb {

/// Appends `M::wrench_count` wrenches per contact to `out`, contact by contact, so wrench
/// `i * M::wrench_count + j` is edge j of contact i. Reusing `out` across calls avoids
/// allocation once its capacity suffices.
template <ContactModel M>
void append_wrenches(const M& model, std::span<const Contact> contacts, const WrenchFrame& frame,
                     std::vector<Wrench>& out) {
  const std::size_t start = out.size();
  out.resize(start + contacts.size() * M::wrench_count);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    model.wrenches(contacts[i], frame,
                   std::span<Wrench, M::wrench_count>(out.data() + start + i * M::wrench_count,
                                                      M::wrench_count));
  }
}

/// The wrenches of `contacts` under `model`, in the order of `append_wrenches`.
template <ContactModel M>
std::vector<Wrench> contact_wrenches(const M& model, std::span<const Contact> contacts,
                                     const WrenchFrame& frame) {
  std::vector<Wrench> out;
  append_wrenches(model, contacts, frame, out);
  return out;
}

}  // namespace graspdb
