#pragma once
/// \file
/// One contact between a finger and the object, in the object's frame: where it is, which way
/// the finger can push, how much friction there is, which hand link made it, and the local
/// frame in which its friction cone is discretised.

#include <cmath>

#include "graspdb/core/types.hpp"

namespace graspdb {

/// The contact frame of a unit inward normal `n`, as the columns (u, v, n).
///
/// The tangent basis is GraspIt!'s (`src/contact/contact.cpp`), so that cone edges and therefore
/// qualities match GraspIt!'s for the same contacts: u = n x (1, 0, 0) normalised, or
/// n x (0, 0, 1) normalised when n is within 1e-6 rad of the x axis; v = n x u. The frame is
/// right-handed, u x v = n. A non-finite or zero normal gives a non-finite frame, which the
/// quality metrics report as `QualityStatus::not_finite`.
inline Mat3 contact_frame(const Vec3& n) noexcept {
  Vec3 u = n.cross(Vec3::UnitX());
  if (!(u.norm() >= 1e-6)) u = n.cross(Vec3::UnitZ());
  u /= u.norm();
  Mat3 frame;
  frame.col(0) = u;
  frame.col(1) = n.cross(u);
  frame.col(2) = n;
  return frame;
}

/// A contact on the object, everything in the object's frame (metres).
///
/// `normal` points into the object: the direction in which the finger can push. `frame`
/// holds the tangent basis (u, v) and the normal as its columns; `make_contact` fills it with
/// `contact_frame(normal)`, and a hand may set its own basis instead.
struct Contact {
  /// Contact point on the object's surface (m).
  Vec3 point = Vec3::Zero();
  /// Inward unit normal.
  Vec3 normal = Vec3::UnitZ();
  /// Coulomb friction coefficient, at least 0 (0 is frictionless).
  double mu = 0.0;
  /// Index of the hand link that touches the object, as the hand numbers its links; -1 when
  /// the contact belongs to no hand (a test, a CSV file).
  int link = -1;
  /// Columns u, v, n: the tangent basis in which friction edges are laid out, and the normal.
  Mat3 frame = Mat3::Identity();
};

/// A contact at `point` with the inward normal `normal` (normalised here; it need not be a
/// unit vector), friction `mu` and hand link `link`, its frame from `contact_frame`. A zero
/// normal becomes NaN, so the metrics report the contact's wrenches as `not_finite`.
inline Contact make_contact(const Vec3& point, const Vec3& normal, double mu,
                            int link = -1) noexcept {
  Contact c;
  c.point = point;
  c.normal = normal / normal.norm();
  c.mu = mu;
  c.link = link;
  c.frame = contact_frame(c.normal);
  return c;
}

}  // namespace graspdb
