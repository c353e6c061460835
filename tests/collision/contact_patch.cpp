// Specification of the contact patch: a box face resting on a large square gives exactly the
// face's corners, on a smaller square the intersection polygon's; a face tilted beyond
// `flush_face_angle` gives none; on random flush poses over a box and a faceted cylinder the
// patch contains every densely sampled face point within the threshold of a flush triangle,
// and its corners are such points; patch_flush_contacts swaps the flush triangles' contacts,
// and those on the patch's rim, for the patch and keeps the others.

#include "graspdb/collision/contact_patch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "graspdb/collision/contacts.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

constexpr double patch_threshold = 1e-4;

Pose patch_pose(const Vec3& p, const Mat3& r = Mat3::Identity()) {
  Pose pose = Pose::Identity();
  pose.linear() = r;
  pose.translation() = p;
  return pose;
}

Mat3 about(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// The square [lo, hi]^2 in the plane z = 0, facing +z: two triangles.
AabbTree square_tree(double lo, double hi) {
  TriMesh mesh;
  mesh.vertices = {Vec3(lo, lo, 0.0), Vec3(hi, lo, 0.0), Vec3(hi, hi, 0.0), Vec3(lo, hi, 0.0)};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return AabbTree(mesh);
}

// The world corners of a box's -z face at `pose`.
std::vector<Vec3> bottom_face(const Box& box, const Pose& pose) {
  const Vec3& h = box.half_extents();
  std::vector<Vec3> face;
  for (const auto& [sx, sy] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
    face.push_back(pose * Vec3(sx * h.x(), sy * h.y(), -h.z() - box.margin()));
  }
  return face;
}

// Every expected point is some corner's object point (within `tolerance`), one to one.
void expect_corners(const std::vector<MeshContact>& corners, const std::vector<Vec3>& expected,
                    double tolerance) {
  ASSERT_EQ(corners.size(), expected.size());
  for (const Vec3& e : expected) {
    const auto near = std::count_if(corners.begin(), corners.end(), [&](const MeshContact& c) {
      return (c.object_point - e).norm() < tolerance;
    });
    EXPECT_EQ(near, 1) << e.transpose();
  }
}

TEST(ContactPatch, BoxFaceOnALargeSquareGivesTheFacesFourCorners) {
  // A 20 x 30 mm face turned 0.3 rad about z, 50 um above a 200 mm square whose diagonal
  // crosses it: the two triangles' pieces join into the face.
  const AabbTree tree = square_tree(-0.1, 0.1);
  const Box box(Vec3(0.01, 0.015, 0.005));
  const double gap = 5e-5;
  const Pose pose = patch_pose(Vec3(0.004, -0.003, 0.005 + gap), about(Vec3::UnitZ(), 0.3));
  const std::vector<Vec3> face = bottom_face(box, pose);
  ContactPatchScratch scratch;
  std::vector<MeshContact> patch;
  EXPECT_EQ(append_face_patch(tree, face, -Vec3::UnitZ(), patch_threshold, scratch, patch), 4u);
  std::vector<Vec3> expected;
  for (const Vec3& p : face) expected.push_back(Vec3(p.x(), p.y(), 0.0));
  expect_corners(patch, expected, 1e-12);
  for (const MeshContact& c : patch) {
    EXPECT_NEAR(c.distance, gap, 1e-12);
    EXPECT_LT((c.shape_point - (c.object_point + gap * Vec3::UnitZ())).norm(), 1e-12);
    EXPECT_EQ(c.normal, Vec3(-Vec3::UnitZ()));
  }
  std::sort(scratch.triangles.begin(), scratch.triangles.end());
  EXPECT_EQ(scratch.triangles, (std::vector<std::uint32_t>{0, 1}));
}

TEST(ContactPatch, FaceOverASmallerSquareGivesTheIntersectionPolygon) {
  // A 20 mm square face turned 45 degrees (a diamond of half-diagonal d = 10 sqrt 2 mm) centred
  // on the corner (10, 10) mm of the square [0, 10]^2 mm: the overlap is the square less the
  // corner at the origin, cut by x + y = 20 mm - d.
  const AabbTree tree = square_tree(0.0, 0.01);
  const Box box(Vec3(0.01, 0.01, 0.004));
  const Pose pose = patch_pose(Vec3(0.01, 0.01, 0.004), about(Vec3::UnitZ(), std::numbers::pi / 4));
  ContactPatchScratch scratch;
  std::vector<MeshContact> patch;
  append_face_patch(tree, bottom_face(box, pose), -Vec3::UnitZ(), patch_threshold, scratch, patch);
  const double cut = 0.02 - 0.01 * std::numbers::sqrt2;
  expect_corners(patch, {Vec3(cut, 0.0, 0.0), Vec3(0.01, 0.0, 0.0), Vec3(0.01, 0.01, 0.0), Vec3(0.0, 0.01, 0.0),
                         Vec3(0.0, cut, 0.0)},
                 1e-12);
}

TEST(ContactPatch, PolytopeFacesAreItsHullsAndPatchAsTheBoxs) {
  // The hull of a box's 8 corners and 7 points inside or on its faces: 6 square faces, and
  // resting on the square as the box does, the same patch.
  const Vec3 h(0.01, 0.015, 0.005);
  std::vector<Vec3> points;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      for (const double sz : {-1.0, 1.0}) points.emplace_back(sx * h.x(), sy * h.y(), sz * h.z());
    }
  }
  for (int k = 0; k < 3; ++k) points.push_back(0.5 * h[k] * Vec3::Unit(k));
  for (int k = 0; k < 3; ++k) points.push_back(h[k] * Vec3::Unit(k) + 0.3 * h[(k + 1) % 3] * Vec3::Unit((k + 1) % 3));
  points.push_back(Vec3::Zero());
  const ConvexPolytope polytope(points);
  ASSERT_EQ(polytope.face_count(), 6u);
  for (std::size_t f = 0; f < 6; ++f) {
    const Vec3 n = polytope.face_normal(f);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    ASSERT_EQ(polytope.face_corners(f).size(), 4u) << f;
    for (const std::uint32_t v : polytope.face_corners(f)) EXPECT_NEAR(polytope.vertices()[v].dot(n), h.dot(n.cwiseAbs()), 1e-12);
  }
  const AabbTree tree = square_tree(-0.1, 0.1);
  const Pose pose = patch_pose(Vec3(0.004, -0.003, 0.005 + 5e-5), about(Vec3::UnitZ(), 0.3));
  ContactPatchScratch scratch;
  std::vector<MeshContact> from_box, from_polytope;
  find_contacts(tree, Box(h), pose, patch_threshold, from_box);
  patch_flush_contacts(tree, Box(h), pose, patch_threshold, from_box, scratch);
  find_contacts(tree, polytope, pose, patch_threshold, from_polytope);
  patch_flush_contacts(tree, polytope, pose, patch_threshold, from_polytope, scratch);
  ASSERT_EQ(from_box.size(), 4u);
  std::vector<Vec3> expected;
  for (const MeshContact& c : from_box) expected.push_back(c.object_point);
  expect_corners(from_polytope, expected, 1e-12);
}

TEST(ContactPatch, FaceTiltedBeyondTheFlushAngleGivesNoPatch) {
  // The face's lowest edge 50 um above the plane: tilted 0.12 rad it is no patch and the
  // nearest-point contacts stay; tilted 0.05 rad it is a strip along that edge, as wide as
  // the threshold allows (the gap grows from 50 to 100 um over 50 um / sin 0.05).
  const AabbTree tree = square_tree(-0.1, 0.1);
  const Box box(Vec3(0.01, 0.015, 0.005));
  for (const double tilt : {0.12, 0.05}) {
    const Mat3 r = about(Vec3::UnitX(), tilt);
    // Lift the box so that its lowest corner is 50 um above z = 0.
    double lowest = 0.0;
    for (const Vec3& p : bottom_face(box, patch_pose(Vec3::Zero(), r))) lowest = std::min(lowest, p.z());
    const Pose pose = patch_pose(Vec3(0.0, 0.0, 5e-5 - lowest), r);
    ContactPatchScratch scratch;
    std::vector<MeshContact> patch;
    const std::size_t corners = append_face_patch(tree, bottom_face(box, pose), r * -Vec3::UnitZ(),
                                                  patch_threshold, scratch, patch);
    std::vector<MeshContact> contacts;
    find_contacts(tree, box, pose, patch_threshold, contacts);
    ASSERT_FALSE(contacts.empty());
    const std::vector<MeshContact> nearest = contacts;
    patch_flush_contacts(tree, box, pose, patch_threshold, contacts, scratch);
    if (tilt > flush_face_angle) {
      EXPECT_EQ(corners, 0u);
      ASSERT_EQ(contacts.size(), nearest.size());
      for (std::size_t i = 0; i < contacts.size(); ++i) EXPECT_EQ(contacts[i].object_point, nearest[i].object_point);
      continue;
    }
    EXPECT_EQ(corners, 4u);
    const double width = 5e-5 / std::sin(tilt) * std::cos(tilt);
    double y_lo = 1.0, y_hi = -1.0;
    for (const MeshContact& c : patch) {
      EXPECT_NEAR(std::abs(c.object_point.x()), 0.01, 1e-12);
      EXPECT_LE(c.distance, patch_threshold + 1e-12);
      y_lo = std::min(y_lo, c.object_point.y());
      y_hi = std::max(y_hi, c.object_point.y());
    }
    EXPECT_NEAR(y_hi - y_lo, width, 1e-9);
    EXPECT_EQ(contacts.size(), 4u);
  }
}

// Is the point p of the face plane inside the convex polygon of the corners' object points
// (projected along `normal`), within `tolerance` metres?
bool inside_patch(const std::vector<MeshContact>& corners, const Vec3& normal, const Vec3& p,
                  double tolerance) {
  if (corners.size() < 3) return false;
  const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Eigen::Vector2d> ring;
  for (const MeshContact& c : corners) ring.emplace_back(c.object_point.dot(u), c.object_point.dot(v));
  const Eigen::Vector2d q(p.dot(u), p.dot(v));
  int positive = 0, negative = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d e = ring[(i + 1) % ring.size()] - ring[i];
    const double side = (e.x() * (q - ring[i]).y() - e.y() * (q - ring[i]).x()) / e.norm();
    if (side > tolerance) ++positive;
    if (side < -tolerance) ++negative;
  }
  return positive == 0 || negative == 0;
}

TEST(ContactPatch, PatchHoldsEveryDenselySampledFlushPointAndNoMore) {
  // Oracle: sample the face on a 61 x 61 grid; a sample is in contact where its projection
  // along a flush triangle's normal falls in the triangle with a gap within the threshold.
  // The patch holds every such sample, and each corner is a point in contact.
  const std::array<TriMesh, 2> meshes{make_box(Vec3(0.04, 0.04, 0.04)), make_cylinder(0.02, 0.08, 64)};
  const Box pad(Vec3(0.012, 0.008, 0.004));
  std::mt19937_64 rng(1503);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double cos_max = std::cos(flush_face_angle);
  int patches = 0, samples_in = 0;
  for (std::size_t object = 0; object < meshes.size(); ++object) {
    const AabbTree tree(meshes[object]);
    const auto triangles = tree.triangles();
    for (int trial = 0; trial < 40; ++trial) {
      // The pad's -z face looks inward at the object's side (x = 20 mm for the box, the
      // radial direction at a random angle for the cylinder), tilted up to 0.09 rad.
      const double phi = object == 0 ? 0.0 : std::numbers::pi * unit(rng);
      const Vec3 radial(std::cos(phi), std::sin(phi), 0.0);
      Mat3 r;
      r.col(0) = Vec3::UnitZ();
      r.col(2) = radial;
      r.col(1) = r.col(2).cross(r.col(0));
      r = r * about(Vec3(unit(rng), unit(rng), 0.0), 0.09 * std::abs(unit(rng)));
      const Vec3 along(0.0, 0.0, 0.03 * unit(rng));
      const Vec3 sideways = r.col(1) * 0.02 * unit(rng);
      const double gap = 1e-4 * unit(rng);
      const Pose pose = patch_pose((0.02 + pad.half_extents().z() + gap) * radial + along + sideways, r);
      const std::vector<Vec3> face = bottom_face(pad, pose);
      const Vec3 outward = -r.col(2);
      ContactPatchScratch scratch;
      std::vector<MeshContact> patch;
      append_face_patch(tree, face, outward, patch_threshold, scratch, patch);
      patches += patch.empty() ? 0 : 1;
      std::vector<Vec3> in_contact;
      constexpr int n = 61;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const double a = static_cast<double>(i) / (n - 1), b = static_cast<double>(j) / (n - 1);
          const Vec3 p = (1 - a) * ((1 - b) * face[2] + b * face[1]) + a * ((1 - b) * face[3] + b * face[0]);
          for (const AabbTree::LeafTriangle& t : triangles) {
            if (-t.normal.dot(outward) < cos_max) continue;
            const double g = (p - t.a).dot(t.normal);
            const Vec3 q = p - g * t.normal;
            const bool in = t.normal.dot((t.b - t.a).cross(q - t.a)) >= 0.0 &&
                            t.normal.dot((t.c - t.b).cross(q - t.b)) >= 0.0 &&
                            t.normal.dot((t.a - t.c).cross(q - t.c)) >= 0.0;
            if (in && std::abs(g) <= patch_threshold) in_contact.push_back(q);
          }
        }
      }
      samples_in += static_cast<int>(in_contact.size());
      if (in_contact.size() >= 3 && patch.size() >= 3) {
        for (const Vec3& q : in_contact) EXPECT_TRUE(inside_patch(patch, outward, q, 1e-9)) << object << " " << trial;
      }
      // Each corner is itself a point of contact: in its triangle, the gap within the
      // threshold, the face's point above it on the face. (How near the nearest sample is
      // depends on the grid: a wedge-shaped piece's tip can be far from every sample.)
      EXPECT_TRUE(in_contact.empty() || !patch.empty()) << object << " " << trial;
      for (const MeshContact& c : patch) {
        const AabbTree::LeafTriangle& t = *std::find_if(triangles.begin(), triangles.end(),
                                                        [&](const auto& x) { return x.id == c.triangle; });
        EXPECT_LE(std::abs(c.distance), patch_threshold + 1e-12);
        EXPECT_NEAR((c.object_point - t.a).dot(t.normal), 0.0, 1e-12);
        for (const auto& [a, b] : {std::pair{&t.a, &t.b}, {&t.b, &t.c}, {&t.c, &t.a}}) {
          EXPECT_GE(t.normal.cross(*b - *a).normalized().dot(c.object_point - *a), -1e-12);
        }
        EXPECT_LT((c.shape_point - (c.object_point + c.distance * t.normal)).norm(), 1e-12);
        EXPECT_NEAR((c.shape_point - face[0]).dot(outward), 0.0, 1e-12);
        EXPECT_TRUE(inside_patch({MeshContact{face[0]}, MeshContact{face[1]}, MeshContact{face[2]}, MeshContact{face[3]}},
                                 outward, c.shape_point, 1e-12));
      }
    }
  }
  EXPECT_GT(patches, 40);
  EXPECT_GT(samples_in, 10000);
}

TEST(ContactPatch, FlushContactsAreSwappedForThePatchAndTheRestKept) {
  // A box resting flat on a 40 mm cube's top at a corner, overhanging two sides, under a
  // triangle tilted 0.62 rad whose lowest corner is 50 um above the box's top face: the top's
  // triangles become the patch (the top's quarter under the box), the side triangles the
  // face's edge touches on the patch's rim go, the tilted triangle's contact stays.
  TriMesh mesh = make_box(Vec3(0.04, 0.04, 0.04));
  const double top = 0.02 + 2e-5 + 0.01;
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back(Vec3(0.02, 0.02, top + 5e-5));
  mesh.vertices.push_back(Vec3(0.02, 0.03, top + 5e-5 + 0.005));
  mesh.vertices.push_back(Vec3(0.03, 0.02, top + 5e-5 + 0.005));
  mesh.triangles.push_back({first, first + 1, first + 2});
  const AabbTree tree(mesh);
  const Box box(Vec3(0.01, 0.01, 0.005));
  const Pose pose = patch_pose(Vec3(0.02, 0.02, 0.02 + 0.005 + 2e-5));
  std::vector<MeshContact> contacts;
  find_contacts(tree, box, pose, patch_threshold, contacts);
  ASSERT_GT(contacts.size(), 4u);  // the top, the sides, the tilted triangle
  ContactPatchScratch scratch;
  patch_flush_contacts(tree, box, pose, patch_threshold, contacts, scratch);
  std::vector<MeshContact> patch;
  ContactPatchScratch face_scratch;
  append_face_patch(tree, bottom_face(box, pose), -Vec3::UnitZ(), patch_threshold, face_scratch, patch);
  expect_corners(patch, {Vec3(0.01, 0.01, 0.02), Vec3(0.02, 0.01, 0.02), Vec3(0.02, 0.02, 0.02), Vec3(0.01, 0.02, 0.02)},
                 1e-12);
  ASSERT_EQ(contacts.size(), 1 + patch.size());
  EXPECT_EQ(contacts[0].triangle, 12u);
  for (std::size_t i = 0; i < patch.size(); ++i) EXPECT_EQ(contacts[1 + i].object_point, patch[i].object_point);
}

TEST(ContactPatch, BadThresholdOrFaceIsRefusedByName) {
  const AabbTree tree = square_tree(0.0, 0.01);
  ContactPatchScratch scratch;
  std::vector<MeshContact> patch;
  const std::vector<Vec3> face{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  EXPECT_THROW(append_face_patch(tree, face, -Vec3::UnitZ(), -1e-4, scratch, patch), Error);
  EXPECT_THROW(append_face_patch(tree, std::span(face).first(2), -Vec3::UnitZ(), 1e-4, scratch, patch), Error);
  try {
    append_face_patch(tree, face, -Vec3::UnitZ(), std::nan(""), scratch, patch);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("threshold"), std::string::npos);
  }
}

}  // namespace
}  // namespace graspdb
