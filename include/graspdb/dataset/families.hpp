#pragma once
/// \file
/// The procedural families of the labelled object set: boxes, cylinders, spheres,
/// ellipsoids, cones, tori, capsules, superquadrics, mugs, glasses, bowls, bottles, hammers,
/// T-handles, screwdrivers, bananas and pears, each drawing random proportions and variants
/// from an `Rng`, in metres and in its natural frame. Every mesh is closed, manifold,
/// consistently wound outward and free of self-intersection. Each family labels its models
/// with a PSB-style label (`household/mug`, `dataset/label.hpp`).

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/dataset/bent_tube.hpp"
#include "graspdb/dataset/box_union.hpp"
#include "graspdb/dataset/mug.hpp"
#include "graspdb/dataset/superquadric.hpp"
#include "graspdb/geometry/aabb.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/revolution.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// One procedural family of the object set.
struct ObjectFamily {
  /// Short name, unique: "mug".
  std::string_view name;
  /// The label of the family's models, as text: "household/mug".
  std::string_view label;
  /// What the family makes and how it varies.
  std::string_view description;
  /// Draws one model of the family at its natural size (m), in its natural frame.
  TriMesh (*generate)(Rng&);
};

namespace detail::families {

inline constexpr int round_segments = 48;

inline TriMesh box(Rng& rng) {
  switch (rng.below(4)) {
    case 0: {  // cube
      const double edge = rng.uniform(0.05, 0.09);
      return make_box(Vec3(edge * rng.uniform(0.9, 1.1), edge * rng.uniform(0.9, 1.1),
                           edge * rng.uniform(0.9, 1.1)));
    }
    case 1: {  // brick
      const double length = rng.uniform(0.08, 0.14);
      return make_box(
          Vec3(length, length * rng.uniform(0.45, 0.65), length * rng.uniform(0.25, 0.4)));
    }
    case 2: {  // slab, a book
      const double length = rng.uniform(0.08, 0.14);
      return make_box(
          Vec3(length, length * rng.uniform(0.7, 0.9), length * rng.uniform(0.1, 0.2)));
    }
    default: {  // stick
      const double length = rng.uniform(0.12, 0.2);
      const double side = rng.uniform(0.015, 0.03);
      return make_box(Vec3(side * rng.uniform(0.8, 1.2), side, length));
    }
  }
}

inline TriMesh cylinder(Rng& rng) {
  switch (rng.below(3)) {
    case 0: {  // can
      const double r = rng.uniform(0.025, 0.045);
      return make_cylinder(r, 2.0 * r * rng.uniform(1.0, 2.0), round_segments);
    }
    case 1: {  // puck, disc
      const double r = rng.uniform(0.03, 0.05);
      return make_cylinder(r, 2.0 * r * rng.uniform(0.2, 0.45), round_segments);
    }
    default: {  // rod
      const double r = rng.uniform(0.01, 0.018);
      return make_cylinder(r, rng.uniform(0.12, 0.22), round_segments);
    }
  }
}

inline TriMesh sphere(Rng& rng) { return make_icosphere(rng.uniform(0.03, 0.075), 3); }

inline TriMesh ellipsoid(Rng& rng) {
  const double a = rng.uniform(0.04, 0.08);
  switch (rng.below(3)) {
    case 0:  // prolate, an egg or a rugby ball
      return make_ellipsoid(Vec3(a, a * rng.uniform(0.45, 0.7), a * rng.uniform(0.45, 0.7)), 3);
    case 1:  // oblate, a pebble
      return make_ellipsoid(Vec3(a, a * rng.uniform(0.85, 1.0), a * rng.uniform(0.3, 0.5)), 3);
    default:  // triaxial
      return make_ellipsoid(Vec3(a, a * rng.uniform(0.6, 0.85), a * rng.uniform(0.35, 0.6)), 3);
  }
}

inline TriMesh cone(Rng& rng) {
  const double r = rng.uniform(0.03, 0.05);
  const double h = rng.uniform(0.06, 0.14);
  if (rng.below(2) == 0) return make_cone(r, h, round_segments);
  const std::array<ProfilePoint, 4> frustum{
      {{0.0, 0.0}, {r, 0.0}, {r * rng.uniform(0.3, 0.7), h}, {0.0, h}}};
  return make_solid_of_revolution(frustum, round_segments);
}

inline TriMesh torus(Rng& rng) {
  const double major = rng.uniform(0.035, 0.06);
  return make_torus(major, major * rng.uniform(0.15, 0.45), round_segments, 24);
}

inline TriMesh capsule(Rng& rng) {
  const double r = rng.uniform(0.015, 0.035);
  return make_capsule(r, r * rng.uniform(2.0, 6.0), 32, 8);
}

inline TriMesh superquadric(Rng& rng) {
  const double a = rng.uniform(0.035, 0.07);
  const Vec3 axes(a, a * rng.uniform(0.6, 1.0), a * rng.uniform(0.5, 1.3));
  const double e1 = rng.uniform(0.3, 1.8);
  const double e2 = rng.uniform(0.3, 1.8);
  return make_superquadric(axes, e1, e2, round_segments, 32);
}

inline TriMesh mug(Rng& rng) {
  MugShape m;
  m.radius = rng.uniform(0.035, 0.05);
  m.height = m.radius * rng.uniform(1.9, 2.6);
  m.wall = rng.uniform(0.003, 0.005);
  m.base = rng.uniform(0.005, 0.008);
  m.handle_span = m.height * rng.uniform(0.45, 0.62);
  m.handle_height = m.height * rng.uniform(0.47, 0.53);
  const double s = 0.5 * m.handle_span;
  const double f = rng.uniform(0.8, 1.2);
  m.handle_reach = s * f;
  // Thick enough to hold, thin enough for the bend (make_mug's curvature rule).
  m.handle_thickness = std::min(rng.uniform(0.007, 0.011), 0.8 * std::min(s / f, s * f * f));
  m.handle_columns = 3 + static_cast<int>(rng.below(3));
  m.segments = round_segments;
  return make_mug(m);
}

inline TriMesh glass(Rng& rng) {
  const double bottom = rng.uniform(0.025, 0.035);
  const double top = bottom * rng.uniform(1.0, 1.35);
  const double height = rng.uniform(0.08, 0.14);
  const double wall = rng.uniform(0.0025, 0.004);
  const double base = rng.uniform(0.005, 0.012);
  const double inner_bottom = bottom + (top - bottom) * base / height - wall;
  const std::array<ProfilePoint, 6> profile{{{0.0, 0.0},
                                             {bottom, 0.0},
                                             {top, height},
                                             {top - wall, height},
                                             {inner_bottom, base},
                                             {0.0, base}}};
  return make_solid_of_revolution(profile, round_segments);
}

inline TriMesh bowl(Rng& rng) {
  // Outer and inner surfaces are concentric spherical caps, the outer one cut flat by a foot.
  const double rim = rng.uniform(0.05, 0.08);
  const double depth = rim * rng.uniform(0.45, 0.9);
  const double wall = rng.uniform(0.004, 0.007);
  const double foot = wall * rng.uniform(0.3, 0.6);
  const double outer = (rim * rim + depth * depth) / (2.0 * depth);  // through (0,0), (rim, depth)
  const double inner = outer - wall;
  const double foot_angle = std::acos((outer - foot) / outer);
  const double rim_angle = std::acos((outer - depth) / outer);
  const double inner_rim_angle = std::acos((outer - depth) / inner);
  constexpr int arc = 16;
  std::vector<ProfilePoint> profile{{0.0, foot}};
  for (int i = 0; i <= arc; ++i) {
    const double a = foot_angle + (rim_angle - foot_angle) * i / arc;
    profile.push_back({outer * std::sin(a), outer - outer * std::cos(a)});
  }
  for (int i = 0; i <= arc; ++i) {
    const double a = inner_rim_angle * (arc - i) / arc;
    profile.push_back({inner * std::sin(a), outer - inner * std::cos(a)});
  }
  profile.back().radius = 0.0;  // the inner bottom's centre, exactly on the axis
  return make_solid_of_revolution(profile, round_segments);
}

inline TriMesh bottle(Rng& rng) {
  const double r = rng.uniform(0.025, 0.04);
  double body = 0.0;
  double shoulder = 0.0;
  double neck_radius = 0.0;
  double neck = 0.0;
  switch (rng.below(3)) {
    case 0:  // wine bottle: long neck, gentle shoulder
      body = rng.uniform(0.12, 0.18);
      shoulder = r * rng.uniform(1.0, 1.6);
      neck_radius = r * rng.uniform(0.3, 0.4);
      neck = rng.uniform(0.05, 0.09);
      break;
    case 1:  // soda bottle
      body = rng.uniform(0.1, 0.15);
      shoulder = r * rng.uniform(0.5, 1.0);
      neck_radius = r * rng.uniform(0.35, 0.5);
      neck = rng.uniform(0.02, 0.04);
      break;
    default:  // jar: wide mouth, short shoulder
      body = rng.uniform(0.06, 0.1);
      shoulder = r * rng.uniform(0.15, 0.3);
      neck_radius = r * rng.uniform(0.7, 0.85);
      neck = rng.uniform(0.01, 0.02);
      break;
  }
  const double chamfer = 0.1 * r;
  const double lip_radius = neck_radius * 1.15;
  const double lip = rng.uniform(0.004, 0.008);
  std::vector<ProfilePoint> profile{{0.0, 0.0}, {r - chamfer, 0.0}, {r, chamfer}, {r, body}};
  constexpr int steps = 8;
  for (int i = 1; i <= steps; ++i) {  // cosine shoulder from the body to the neck
    const double t = static_cast<double>(i) / steps;
    profile.push_back({neck_radius + (r - neck_radius) * 0.5 * (1.0 + std::cos(std::numbers::pi * t)),
                       body + shoulder * t});
  }
  const double top = body + shoulder + neck;
  profile.push_back({neck_radius, top});
  profile.push_back({lip_radius, top});
  profile.push_back({lip_radius, top + lip});
  profile.push_back({0.0, top + lip});
  return make_solid_of_revolution(profile, round_segments);
}

inline TriMesh hammer(Rng& rng) {
  const double side = rng.uniform(0.022, 0.032);
  const double length = rng.uniform(0.22, 0.32);
  const double head = rng.uniform(0.09, 0.13);
  const double head_width = rng.uniform(0.022, 0.032);
  const double head_height = rng.uniform(0.025, 0.035);
  const double offset = head * rng.uniform(-0.2, 0.2);
  const std::array<Aabb, 2> boxes{{
      {Vec3(-0.5 * side, -0.5 * side, 0.0), Vec3(0.5 * side, 0.5 * side, length)},
      {Vec3(offset - 0.5 * head, -0.5 * head_width, length - head_height),
       Vec3(offset + 0.5 * head, 0.5 * head_width, length)},
  }};
  return make_box_union(boxes);
}

inline TriMesh t_handle(Rng& rng) {
  const double shaft = rng.uniform(0.008, 0.014);
  const double length = rng.uniform(0.1, 0.18);
  const double bar = rng.uniform(0.08, 0.12);
  const double bar_width = rng.uniform(0.016, 0.026);
  const double bar_height = rng.uniform(0.016, 0.026);
  const std::array<Aabb, 2> boxes{{
      {Vec3(-0.5 * shaft, -0.5 * shaft, 0.0), Vec3(0.5 * shaft, 0.5 * shaft, length)},
      {Vec3(-0.5 * bar, -0.5 * bar_width, length), Vec3(0.5 * bar, 0.5 * bar_width, length + bar_height)},
  }};
  return make_box_union(boxes);
}

inline TriMesh screwdriver(Rng& rng) {
  const double grip = rng.uniform(0.012, 0.018);
  const double handle = rng.uniform(0.08, 0.12);
  const double shaft = rng.uniform(0.0025, 0.004);
  const double blade = rng.uniform(0.07, 0.15);
  std::vector<ProfilePoint> profile{{0.0, 0.0}};
  constexpr int butt = 5;  // the rounded end of the handle
  for (int i = 1; i <= butt; ++i) {
    const double a = 0.5 * std::numbers::pi * i / butt;
    profile.push_back({grip * std::sin(a), 0.5 * grip * (1.0 - std::cos(a))});
  }
  profile.push_back({grip, handle - 0.2 * grip});
  profile.push_back({2.2 * shaft, handle});
  profile.push_back({shaft, handle + 0.005});
  profile.push_back({shaft, handle + blade});
  profile.push_back({0.35 * shaft, handle + blade + 0.01});
  profile.push_back({0.0, handle + blade + 0.01});
  return make_solid_of_revolution(profile, 32);
}

inline TriMesh banana(Rng& rng) {
  return make_bent_tube(rng.uniform(0.08, 0.14), rng.uniform(0.8, 1.5), rng.uniform(0.014, 0.02),
                        rng.uniform(2.0, 4.0), 24, 40);
}

inline TriMesh pear(Rng& rng) {
  const double r = rng.uniform(0.03, 0.045);
  const double height = r * rng.uniform(2.2, 3.0);
  const double taper = rng.uniform(0.3, 0.55);
  const double waist = rng.uniform(0.1, 0.3);
  constexpr int steps = 32;
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= steps; ++i) {
    const double phi = std::numbers::pi * i / steps;
    const double s = 0.5 * (1.0 - std::cos(phi));
    const double neck = 1.0 - waist * std::exp(-std::pow((s - 0.72) / 0.12, 2));
    const double radius = (i == 0 || i == steps) ? 0.0 : r * std::sin(phi) * (1.0 - taper * s) * neck;
    profile.push_back({radius, height * s});
  }
  return make_solid_of_revolution(profile, round_segments);
}

}  // namespace detail::families

/// The families of the object set, in a fixed order (a model's family is its id modulo the
/// number of families).
inline constexpr std::array<ObjectFamily, 17> object_families{{
    {"box", "primitive/box", "cube, brick, book-like slab or stick", detail::families::box},
    {"cylinder", "primitive/cylinder", "can, puck or rod", detail::families::cylinder},
    {"sphere", "primitive/sphere", "ball of radius 3 to 7.5 cm", detail::families::sphere},
    {"ellipsoid", "primitive/ellipsoid", "prolate, oblate or triaxial", detail::families::ellipsoid},
    {"cone", "primitive/cone", "cone or frustum", detail::families::cone},
    {"torus", "primitive/torus", "thin ring to fat doughnut", detail::families::torus},
    {"capsule", "primitive/capsule", "short to long pill", detail::families::capsule},
    {"superquadric", "blob/superquadric", "superellipsoid, rounded box to pinched star",
     detail::families::superquadric},
    {"mug", "household/mug", "cup with a wall, a bottom and a handle joined to it (genus 1)",
     detail::families::mug},
    {"glass", "household/glass", "tumbler with a tapered wall", detail::families::glass},
    {"bowl", "household/bowl", "spherical-cap bowl with a wall and a flat foot",
     detail::families::bowl},
    {"bottle", "household/bottle", "solid wine bottle, soda bottle or jar", detail::families::bottle},
    {"hammer", "tool/hammer", "square handle with a head on top, centred or offset",
     detail::families::hammer},
    {"t_handle", "tool/t_handle", "thin shaft under a crossbar", detail::families::t_handle},
    {"screwdriver", "tool/screwdriver", "rounded grip, ferrule, thin shaft, flat tip",
     detail::families::screwdriver},
    {"banana", "food/banana", "bent tube with rounded tips", detail::families::banana},
    {"pear", "food/pear", "tapered body of revolution with a waist", detail::families::pear},
}};

/// The family called `name`. Throws `Error` naming the known families otherwise.
inline const ObjectFamily& object_family(std::string_view name) {
  for (const ObjectFamily& f : object_families) {
    if (f.name == name) return f;
  }
  std::string known;
  for (const ObjectFamily& f : object_families) known += (known.empty() ? "" : ", ") + std::string(f.name);
  throw Error("object family", std::string(name), "unknown; known: " + known);
}

/// One model of `family` at its natural size and in its natural frame (m), drawn from `rng`.
inline TriMesh generate_object(const ObjectFamily& family, Rng& rng) { return family.generate(rng); }

/// One model of the family called `name`; throws as `object_family`.
inline TriMesh generate_object(std::string_view name, Rng& rng) {
  return generate_object(object_family(name), rng);
}

}  // namespace graspdb
