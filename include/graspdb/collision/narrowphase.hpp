#pragma once
/// \file
/// Which algorithm decides whether a convex shape touches a triangle.

namespace graspdb {

/// The shape-vs-triangle intersection test behind `intersects`, run on the triangles that
/// survive the tree and a separating-axis test against the shape's box. The three agree
/// wherever the true gap is clear of zero, except that libccd's GJK calls rare overlaps of
/// rounded shapes free (seen: 1 or 2 pairs in 4000, up to 1 mm deep; tests/collision/
/// gjk.cpp). Measured in
/// benchmarks/micro/collision.cpp (box, capsule and 60-point polytope links on tori of 1k
/// to 100k triangles), libccd's MPR takes 1.1 to 1.8 times as long per query as `gjk`, and
/// libccd's GJK 1.2 to 2.3 times.
enum class Narrowphase {
  /// The toolkit's own GJK on the shape's core, stopping at the first separating axis or as
  /// soon as the core comes within the rounding radius. The fastest; the default.
  gjk,
  /// libccd's GJK intersection test (`ccdGJKIntersect`), shapes reached through
  /// per-type static support callbacks.
  ccd_gjk,
  /// libccd's Minkowski portal refinement test (`ccdMPRIntersect`).
  ccd_mpr,
};

}  // namespace graspdb
