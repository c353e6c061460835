// The built-in Barrett's link shapes (barrett.hpp) against the BH8-280 URDF's collision bodies
// (examples/data/hands/barrett-bh8-280/bhand_model.urdf, read through urdfdom; its OBJ meshes
// read here object by object, since base_link_cylinder.obj holds two separate prisms whose one
// hull, read_urdf_hand's, would be larger than either), each URDF body moved into the built-in
// link frame by
// `barrett_link_in_urdf`: every URDF body lies inside its link's built-in shapes, and every
// point of those shapes lies within 2 mm of the URDF bodies. Containment and distance to the
// built-in shapes are computed by hand (they are boxes and cylinders), the distance to a URDF
// mesh hull by the toolkit's GJK.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "graspdb/collision/shape_pair.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/hand.hpp"
#include "graspdb/hand/urdf/barrett_urdf_map.hpp"
#include "graspdb/hand/urdf/read_urdf_hand.hpp"

namespace graspdb {
namespace {

using BarrettBodiesHand = Hand<Barrett<Rubber>>;

const UrdfHand& bh8_280() {
  static const UrdfHand hand = read_urdf_hand(std::filesystem::path(GRASPDB_EXAMPLES_DATA_DIR) /
                                              "hands/barrett-bh8-280/bhand_model.urdf");
  return hand;
}

const UrdfLink& bh8_280_link(int built_in_link) {
  for (const UrdfLink& link : bh8_280().links) {
    if (link.name == barrett_urdf_link_names[static_cast<std::size_t>(built_in_link)]) return link;
  }
  throw std::runtime_error("no URDF link for built-in link " + std::to_string(built_in_link));
}

// Points on the surface of the box [-h, h]: an n x n grid on each face, edges and corners
// included.
std::vector<Vec3> box_surface(const Vec3& h, int n) {
  std::vector<Vec3> points;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const double side : {-1.0, 1.0}) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          Vec3 p;
          p[axis] = side * h[axis];
          p[u] = h[u] * (2.0 * i / (n - 1) - 1.0);
          p[v] = h[v] * (2.0 * j / (n - 1) - 1.0);
          points.push_back(p);
        }
      }
    }
  }
  return points;
}

// Points on the surface of the cylinder of `radius` about z, z in [-half_height, half_height]:
// `around` angles from 0 on the side (at n heights) and on both caps (at n radii).
std::vector<Vec3> cylinder_surface(double radius, double half_height, int around, int n) {
  std::vector<Vec3> points;
  for (int a = 0; a < around; ++a) {
    const double angle = 2.0 * std::numbers::pi * a / around;
    const Vec3 out(std::cos(angle), std::sin(angle), 0.0);
    for (int i = 0; i < n; ++i) {
      points.push_back(radius * out + half_height * (2.0 * i / (n - 1) - 1.0) * Vec3::UnitZ());
      for (const double side : {-1.0, 1.0}) {
        points.push_back(radius * i / (n - 1) * out + side * half_height * Vec3::UnitZ());
      }
    }
  }
  return points;
}

// How far `p` (shape frame) lies outside a built-in shape: 0 inside.
double outside_distance(const AnyShape& shape, const Vec3& p) {
  if (const auto* box = std::get_if<Box>(&shape)) {
    return (p.cwiseAbs() - box->half_extents()).cwiseMax(0.0).norm();
  }
  if (const auto* cylinder = std::get_if<Cylinder>(&shape)) {
    const double radial = std::max(std::hypot(p.x(), p.y()) - cylinder->radius(), 0.0);
    const double axial = std::max(std::abs(p.z()) - cylinder->half_height(), 0.0);
    return std::hypot(radial, axial);
  }
  throw std::runtime_error("the built-in Barrett has only boxes and cylinders");
}

// One convex piece of a URDF body, in its collision frame: a box, or one prism of a mesh.
struct UrdfPiece {
  Pose origin;
  std::variant<Vec3, std::vector<Vec3>> box_or_points;  // half extents, or the prism's vertices
};

std::vector<UrdfPiece> urdf_pieces(const UrdfLink& link) {
  std::vector<UrdfPiece> pieces;
  for (const UrdfCollision& c : link.collisions) {
    if (const auto* box = std::get_if<UrdfBox>(&c.geometry)) {
      pieces.push_back({c.origin, box->half_extents});
    } else {
      // The reader gives each body of a mesh (the palm's OBJ: the palm and the thumb's hinge)
      // its own hull.
      pieces.push_back({c.origin, std::get<UrdfMesh>(c.geometry).hull_vertices});
    }
  }
  return pieces;
}

// Samples of a piece, in its collision frame: a box's faces; a prism's vertices and the
// midpoint of every pair of them (on its faces and inside it).
std::vector<Vec3> piece_samples(const UrdfPiece& piece) {
  if (const auto* h = std::get_if<Vec3>(&piece.box_or_points)) return box_surface(*h, 9);
  const auto& vertices = std::get<std::vector<Vec3>>(piece.box_or_points);
  std::vector<Vec3> points = vertices;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    for (std::size_t j = i + 1; j < vertices.size(); ++j)
      points.push_back(0.5 * (vertices[i] + vertices[j]));
  }
  return points;
}

// The distance from `p` (collision frame) to a piece: 0 inside.
double piece_distance(const UrdfPiece& piece, const Vec3& p) {
  if (const auto* h = std::get_if<Vec3>(&piece.box_or_points))
    return (p.cwiseAbs() - *h).cwiseMax(0.0).norm();
  const AnyShape hull = ConvexPolytope(std::get<std::vector<Vec3>>(piece.box_or_points));
  Pose at = Pose::Identity();
  at.translation() = p;
  return std::max(shape_gap(hull, Pose::Identity(), AnyShape(Sphere(0.0)), at, 1.0), 0.0);
}

TEST(BarrettBodies, EveryLinkHasItsUrdfBodies) {
  const BarrettBodiesHand hand;
  for (int k = 0; k < BarrettBodiesHand::link_count; ++k) {
    const auto [first, last] = hand.link_shapes(k);
    EXPECT_EQ(static_cast<std::size_t>(last - first), urdf_pieces(bh8_280_link(k)).size())
        << hand.link(k).name;
  }
}

TEST(BarrettBodies, EveryUrdfBodyLiesInsideItsBuiltInLink) {
  const BarrettBodiesHand hand;
  for (int k = 0; k < BarrettBodiesHand::link_count; ++k) {
    const Pose urdf_in_link = barrett_link_in_urdf(k).inverse(Eigen::Isometry);
    const auto [first, last] = hand.link_shapes(k);
    for (const UrdfPiece& piece : urdf_pieces(bh8_280_link(k))) {
      double worst = 0.0;
      for (const Vec3& sample : piece_samples(piece)) {
        const Vec3 p = urdf_in_link * piece.origin * sample;
        double outside = std::numeric_limits<double>::infinity();
        for (int s = first; s < last; ++s) {
          const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(s)];
          outside = std::min(
              outside, outside_distance(placed.shape, placed.offset.inverse(Eigen::Isometry) * p));
        }
        worst = std::max(worst, outside);
      }
      EXPECT_LE(worst, 1e-9) << hand.link(k).name << ", piece at "
                             << piece.origin.translation().transpose();
    }
  }
}

TEST(BarrettBodies, EveryPointOfTheBuiltInShapesIsWithinTwoMillimetresOfTheUrdfBodies) {
  // The boxes are the URDF's own; the cylinders stand for the URDF's 32-sided prisms, which
  // they exceed by 1 um + r (1 - cos(pi / 32)) in the middle of each side: 0.218 mm on the
  // palm's round body (r = 45 mm), 0.078 mm on the hinges (16 mm), give or take the OBJ's
  // rounding to 1 um.
  // 256 angles from 0 hit those middles: the prisms' vertices lie at multiples of 11.25 deg.
  const BarrettBodiesHand hand;
  const double spare = 1.0 - std::cos(std::numbers::pi / 32.0);
  for (int k = 0; k < BarrettBodiesHand::link_count; ++k) {
    const std::vector<UrdfPiece> pieces = urdf_pieces(bh8_280_link(k));
    const Pose link_in_urdf = barrett_link_in_urdf(k);
    const auto [first, last] = hand.link_shapes(k);
    double worst = 0.0;
    for (int s = first; s < last; ++s) {
      const PlacedShape& placed = hand.shapes()[static_cast<std::size_t>(s)];
      std::vector<Vec3> samples;
      if (const auto* box = std::get_if<Box>(&placed.shape)) {
        samples = box_surface(box->half_extents(), 9);
      } else {
        const auto& cylinder = std::get<Cylinder>(placed.shape);
        samples = cylinder_surface(cylinder.radius(), cylinder.half_height(), 256, 5);
      }
      for (const Vec3& sample : samples) {
        const Vec3 p = link_in_urdf * placed.offset * sample;
        double distance = std::numeric_limits<double>::infinity();
        for (const UrdfPiece& piece : pieces) {
          distance =
              std::min(distance, piece_distance(piece, piece.origin.inverse(Eigen::Isometry) * p));
        }
        worst = std::max(worst, distance);
      }
    }
    EXPECT_LE(worst, 0.002) << hand.link(k).name;
    const bool palm = k == 0, knuckle = k == 1 || k == 4;
    const double expected = palm ? 1e-6 + 0.045 * spare : knuckle ? 1e-6 + 0.016 * spare : 0.0;
    EXPECT_NEAR(worst, expected, palm || knuckle ? 1e-6 : 1e-9) << hand.link(k).name;
    RecordProperty(std::string(hand.link(k).name) + "_spare_mm", std::to_string(1e3 * worst));
  }
}

}  // namespace
}  // namespace graspdb
