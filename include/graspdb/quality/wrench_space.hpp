#pragma once
/// \file
/// The grasp wrench space (GWS) whose shape the quality metrics measure.
///
/// The L1 GWS (Ferrari and Canny 1992; GraspIt!'s "L1 Norm", the one the planners and the
/// database use) is the convex hull of the union of all contacts' edge wrenches: the wrenches
/// the grasp can apply when the contact normal forces sum to 1. The metrics take that union
/// as a plain span of wrenches (contact/wrenches.hpp builds it). The L-infinity GWS, every
/// contact at unit normal force at once, is the Minkowski sum of the contacts' edge sets:
/// `minkowski_wrench_space` enumerates it, and the metrics accept the result like any set.

#include <algorithm>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"

namespace graspdb {

/// The origin counts as strictly inside the GWS only if the largest origin-centred ball in
/// the hull has a radius above `closure_margin * wrench_scale(wrenches)`. Closer to the
/// boundary the answer is decided by rounding, so form closure, epsilon and the fast and
/// Qhull paths all use this one definition and agree.
inline constexpr double closure_margin = 1e-10;

/// The largest wrench norm: the scale every tolerance of the metrics is relative to.
inline double wrench_scale(std::span<const Wrench> wrenches) noexcept {
  double scale = 0.0;
  for (const Wrench& w : wrenches) scale = std::max(scale, w.norm());
  return scale;
}

/// The L-infinity GWS of contacts that contribute `per_contact` consecutive wrenches each (the
/// layout of `append_wrenches`): all sums of one wrench per contact, per_contact^contacts
/// points. Costly: 4 contacts of 8 edges give 4,096 points, 8 contacts 16.8 million; throws
/// `Error` when the count would exceed `max_points` or `wrenches` is not a whole number of
/// contacts.
inline std::vector<Wrench> minkowski_wrench_space(std::span<const Wrench> wrenches,
                                                  std::size_t per_contact,
                                                  std::size_t max_points = std::size_t{1} << 20) {
  if (per_contact == 0 || wrenches.size() % per_contact != 0) {
    throw Error("wrench set", "size " + std::to_string(wrenches.size()),
                "not a whole number of contacts of " + std::to_string(per_contact) +
                    " wrenches");
  }
  const std::size_t contacts = wrenches.size() / per_contact;
  std::size_t count = contacts == 0 ? 0 : 1;
  for (std::size_t i = 0; i < contacts; ++i) {
    if (count > max_points / per_contact) {
      throw Error("wrench set", std::to_string(contacts) + " contacts",
                  "the L-infinity wrench space would exceed " + std::to_string(max_points) +
                      " points");
    }
    count *= per_contact;
  }
  std::vector<Wrench> sums;
  sums.reserve(count);
  if (contacts == 0) return sums;
  sums.assign(wrenches.begin(), wrenches.begin() + static_cast<std::ptrdiff_t>(per_contact));
  std::vector<Wrench> next;
  for (std::size_t i = 1; i < contacts; ++i) {
    next.clear();
    for (const Wrench& partial : sums) {
      for (std::size_t j = 0; j < per_contact; ++j) next.push_back(partial + wrenches[i * per_contact + j]);
    }
    sums.swap(next);
  }
  return sums;
}

}  // namespace graspdb
