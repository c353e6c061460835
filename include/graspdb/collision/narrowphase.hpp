#pragma once
/// \file
/// Which algorithm decides whether a convex shape touches a triangle.

namespace graspdb {

/// The shape-vs-triangle intersection test behind the mesh queries. All three give the same
/// answer away from grazing contact (within about 1e-9 m they may differ); they differ in
/// speed, measured in benchmarks/micro/collision.cpp (see benchmarks/results).
enum class Narrowphase {
  /// The toolkit's own GJK on the shapes' cores, stopping at the first separating axis or
  /// as soon as the cores come within the rounding radius. The fastest; the default.
  gjk,
  /// libccd's GJK intersection test (`ccdGJKIntersect`), shapes reached through
  /// per-type static support callbacks.
  ccd_gjk,
  /// libccd's Minkowski portal refinement test (`ccdMPRIntersect`).
  ccd_mpr,
};

}  // namespace graspdb
