#pragma once
/// \file
/// Where a convex shape comes near a mesh: the record produced by the contact search and
/// the shape-to-mesh distance query.

#include <cstdint>

#include "graspdb/core/types.hpp"

namespace graspdb {

/// One triangle near a shape. Points and normal are in the object (mesh) frame, metres.
struct MeshContact {
  /// The triangle's point nearest the shape.
  Vec3 object_point = Vec3::Zero();
  /// The shape's surface point (margin included) nearest the triangle; for deep
  /// penetration (the shape's core crossing the triangle), a point of the overlap.
  Vec3 shape_point = Vec3::Zero();
  /// The triangle's inward unit normal, minus its outward face normal: the direction in
  /// which a finger touching there pushes the object. Zero for a zero-area triangle.
  Vec3 normal = Vec3::Zero();
  /// The signed gap: positive when apart, negative when the shape overlaps the triangle
  /// (minus the penetration depth).
  double distance = 0.0;
  /// The triangle's index in the source mesh.
  std::uint32_t triangle = 0;
};

}  // namespace graspdb
