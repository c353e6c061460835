#pragma once
/// \file
/// `hand_digest(hand)`: a 64-bit digest of everything in a hand that shapes the grasps it
/// produces, so that a database can tell whether the hand of a given name is still the hand
/// its grasps were planned with (a hand generated from a URDF may change between two runs).
///
/// Covered: the sizes (DOFs, eigengrasps, joints, links, chains); every field of the DOF,
/// joint and chain tables (names included); every link's name, chain, joint, contact kind,
/// friction, `collides_with_palm`, `counts_in_grasp` and shapes (kind, every parameter,
/// margin, offset pose); the eigengrasp basis, origin and amplitude ranges and the approach
/// frame as `Hand` holds them (the basis' columns normalised, the origin clamped into the
/// limits); the names and wrench counts of
/// the contact model and of the soft contact model, if any; every chain's fingertip point.
/// Not covered: the hand's registry `name` (the database keys the digest by it).
///
/// Every double enters by its exact bits: any change, however small (one ulp, the sign of a
/// zero), changes the digest; two builds of the same policy give the same digest on any
/// platform, in any run.
///
/// Algorithm: FNV-1a 64 (`core/fnv1a.hpp`) over a canonical byte stream made of
/// 8-byte little-endian words: an integer (or a bool, an enum's value) as its two's
/// complement, a double as its IEEE-754 bits, a string as its length in bytes followed by its
/// bytes. The stream begins with the string "graspdb hand digest 1", then, in this order:
/// - dof, eigengrasp_dim, joint_count, link_count, chain_count;
/// - per DOF: name, lower, upper, velocity, kind (rigid 0, breakaway 1);
/// - per joint: chain, dof, ratio, offset, d, a, alpha, lower, upper, kind (revolute 0,
///   prismatic 1, fixed 2), name, origin xyz, origin rpy, axis;
/// - per chain: translation, rotation (row-major), rpy, axis-angle axis, angle;
/// - per link: name, chain, joint, contact (point 0, soft 1), mu, collides_with_palm,
///   counts_in_grasp, the number of shapes, then per shape its kind (sphere 0, box 1, capsule 2, cylinder 3,
///   convex polytope 4), its parameters (sphere: radius; box: half extents x y z; capsule:
///   radius, half length; cylinder: radius, half height; polytope: the number of hull
///   vertices kept, then each vertex x y z), its margin, and its offset pose as the 3 x 4
///   matrix [R | t] row by row;
/// - the eigengrasp basis row by row, the eigengrasp origin, each eigengrasp's amplitude range
///   (lower, upper), the approach frame [R | t] row by row;
/// - the contact model's name and wrench count; 1, name and wrench count of the soft contact
///   model, or 0 without one;
/// - per chain, its fingertip point x y z (the tip link's origin for a hand without
///   `fingertips()`).
/// The digest is written as 16 lowercase hex digits (`hand_digest_text`).

#include <array>
#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "graspdb/core/fnv1a.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/convex_shapes.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/spec.hpp"

namespace graspdb {

namespace detail {

/// The canonical byte stream of `hand_digest` (see the file comment), built word by word.
class HandDigestStream {
 public:
  void integer(std::int64_t v) {
    auto u = static_cast<std::uint64_t>(v);
    for (int i = 0; i < 8; ++i, u >>= 8) bytes_ += static_cast<char>(u & 0xff);
  }
  void real(double v) { integer(static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(v))); }
  void text(std::string_view s) {
    integer(static_cast<std::int64_t>(s.size()));
    bytes_ += s;
  }
  template <std::size_t N>
  void reals(const std::array<double, N>& values) {
    for (const double v : values) real(v);
  }
  void vector(const Vec3& v) {
    for (int i = 0; i < 3; ++i) real(v[i]);
  }
  /// [R | t] row by row.
  void pose(const Pose& p) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) real(p.linear()(r, c));
      real(p.translation()[r]);
    }
  }
  void shape(const PlacedShape& placed) {
    integer(static_cast<std::int64_t>(placed.shape.index()));
    std::visit([this](const auto& s) { parameters(s); }, placed.shape);
    std::visit([this](const auto& s) { real(s.margin()); }, placed.shape);
    pose(placed.offset);
  }

  const std::string& bytes() const noexcept { return bytes_; }

 private:
  void parameters(const Sphere& s) { real(s.radius()); }
  void parameters(const Box& s) { vector(s.half_extents()); }
  void parameters(const Capsule& s) {
    real(s.radius());
    real(s.half_length());
  }
  void parameters(const Cylinder& s) {
    real(s.radius());
    real(s.half_height());
  }
  void parameters(const ConvexPolytope& s) {
    integer(static_cast<std::int64_t>(s.vertices().size()));
    for (const Vec3& v : s.vertices()) vector(v);
  }

  std::string bytes_;
};

static_assert(std::is_same_v<AnyShape, std::variant<Sphere, Box, Capsule, Cylinder, ConvexPolytope>>,
              "hand_digest's shape kinds are AnyShape's alternatives in this order");

/// The byte stream `hand_digest` hashes.
template <HandModel H>
std::string hand_digest_stream(const Hand<H>& hand) {
  using Model = Hand<H>;
  HandDigestStream out;
  out.text("graspdb hand digest 1");
  for (const int n : {Model::dof, Model::eigengrasp_dim, Model::joint_count, Model::link_count,
                      Model::chain_count}) {
    out.integer(n);
  }
  for (int d = 0; d < Model::dof; ++d) {
    const DofSpec& s = hand.dof_spec(d);
    out.text(s.name);
    out.real(s.lower);
    out.real(s.upper);
    out.real(s.velocity);
    out.integer(static_cast<std::int64_t>(s.kind));
  }
  for (int j = 0; j < Model::joint_count; ++j) {
    const JointSpec& s = hand.joint(j);
    out.integer(s.chain);
    out.integer(s.dof);
    for (const double v : {s.ratio, s.offset, s.d, s.a, s.alpha, s.lower, s.upper}) out.real(v);
    out.integer(static_cast<std::int64_t>(s.kind));
    out.text(s.name);
    out.reals(s.origin.xyz);
    out.reals(s.origin.rpy);
    out.reals(s.axis);
  }
  for (const ChainSpec& c : H::chains) {
    out.reals(c.translation);
    out.reals(c.rotation);
    out.reals(c.rpy);
    out.reals(c.axis_angle.axis);
    out.real(c.axis_angle.angle);
  }
  for (const LinkSpec& link : hand.links()) {
    out.text(link.name);
    out.integer(link.chain);
    out.integer(link.joint);
    out.integer(static_cast<std::int64_t>(link.contact));
    out.real(link.mu);
    out.integer(link.collides_with_palm ? 1 : 0);
    out.integer(link.counts_in_grasp ? 1 : 0);
    out.integer(static_cast<std::int64_t>(link.shapes.size()));
    for (const PlacedShape& s : link.shapes) out.shape(s);
  }
  for (int r = 0; r < Model::dof; ++r) {
    for (int c = 0; c < Model::eigengrasp_dim; ++c) out.real(hand.eigengrasp_basis()(r, c));
  }
  for (int r = 0; r < Model::dof; ++r) out.real(hand.eigengrasp_origin()[r]);
  for (int e = 0; e < Model::eigengrasp_dim; ++e) {
    out.real(hand.amplitude_range(e).lower);
    out.real(hand.amplitude_range(e).upper);
  }
  out.pose(hand.approach_frame());
  out.text(H::contact_model::name);
  out.integer(static_cast<std::int64_t>(H::contact_model::wrench_count));
  if constexpr (HasSoftContactModel<H>) {
    out.integer(1);
    out.text(H::soft_contact_model::name);
    out.integer(static_cast<std::int64_t>(H::soft_contact_model::wrench_count));
  } else {
    out.integer(0);
  }
  for (int c = 0; c < Model::chain_count; ++c) out.vector(hand.fingertip(c));
  return out.bytes();
}

}  // namespace detail

/// The digest of `hand` (see the file comment): FNV-1a 64 of its canonical byte stream.
template <HandModel H>
std::uint64_t hand_digest(const Hand<H>& hand) {
  return fnv1a(detail::hand_digest_stream(hand));
}

/// `hand_digest(hand)` as 16 lowercase hex digits, the form databases record and print.
template <HandModel H>
std::string hand_digest_text(const Hand<H>& hand) {
  return hex64(hand_digest(hand));
}

}  // namespace graspdb
