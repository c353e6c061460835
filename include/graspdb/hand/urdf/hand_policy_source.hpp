#pragma once
/// \file
/// A URDF hand as the C++ source of a hand policy (`graspdb hand-policy`, CMake's
/// `graspdb_add_hand`): one header defining one struct that models `HandModel`, its tables
/// written as a person would write them (joints as URDF origin + axis rows, shapes at URDF
/// origins, rotations as roll-pitch-yaw), so that the compiled policy is as fast as the
/// hand-written ones and its tables can be read and diffed.
///
/// The mapping (urdf_hand_layout.hpp): fixed joints are folded into the links they carry; every
/// movable joint becomes a joint row of its finger chain (`revolute_joint` for revolute and
/// continuous joints, `prismatic_joint`), following its DOF through its `<mimic>` coupling
/// (`value = multiplier * q + offset`: the ratio is the multiplier, a revolute joint's offset
/// is the mimic offset, a prismatic joint's offset is folded into its origin as a slide along
/// its axis); limits are the URDF's. Every link with collision geometry becomes a link of its
/// shapes (boxes, cylinders, spheres, mesh hulls). What the URDF leaves open comes from
/// `HandPolicyConfig` or its documented default (hand_policy_config.hpp), derived here from
/// the geometry:
/// - the fingertip of a chain is the centre of the bounding box of its last body's shapes;
/// - a DOF's closing direction is sampled at the middle of every DOF's range: moving it from
///   its lower to its upper limit changes the fingertips' mean distance from the palm's centre
///   (the centre of its shapes' bounding box) by delta, and moves them by m on average; the
///   DOF closes toward the end where the fingertips are nearer the palm, unless |delta| < m / 4
///   (a spread, velocity 0); velocity 1 for revolute DOFs (0.01 rad a closing step), 0.1 for
///   prismatic ones (1 mm a step);
/// - where the collision bodies leave gaps between consecutive links of a chain (more than the
///   0.1 mm contact threshold at some sampled posture), `chain_gap_tolerance`, the widest
///   gap with a margin, tells the hand battery so;
/// - a link collides with the palm unless its shapes touch the palm's at the open posture
///   (every DOF at its non-closing limit) or at mid-range: links hinged at the palm's edge
///   always touch it;
/// - the approach direction points from the palm's centre toward the centroid of the
///   fingertips with every DOF at its closing limit; the approach frame's z axis is that
///   direction and its origin the palm's front: on the line through the palm's centre, as far
///   along the direction as the palm's farthest point.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "graspdb/collision/shape_pair.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/hand/default_eigengrasps.hpp"
#include "graspdb/hand/placement.hpp"
#include "graspdb/hand/spec.hpp"
#include "graspdb/hand/urdf/hand_policy_config.hpp"
#include "graspdb/hand/urdf/urdf_dofs.hpp"
#include "graspdb/hand/urdf/urdf_hand.hpp"
#include "graspdb/hand/urdf/urdf_hand_layout.hpp"
#include "graspdb/hand/urdf/urdf_kinematics.hpp"

namespace graspdb {

/// Who the generated hand is and where it came from.
struct HandPolicyIdentity {
  /// The hand's registry name (CLI, database): lowercase letters, digits and '-', starting
  /// with a letter (`is_hand_policy_name`).
  std::string name;
  /// Lines for the header's comment naming the source files and their digests.
  std::vector<std::string> provenance;
};

/// Whether `name` may name a generated hand: [a-z][a-z0-9-]*, no '-' at the end or twice.
inline bool is_hand_policy_name(const std::string& name) noexcept {
  if (name.empty() || name.size() > 64 || !(name[0] >= 'a' && name[0] <= 'z') || name.back() == '-') return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || (c == '-' && name[i - 1] != '-');
    if (!ok) return false;
  }
  return true;
}

/// The policy's C++ type name for a hand name: `franka-hand` -> `FrankaHand`.
inline std::string hand_policy_type_name(const std::string& name) {
  std::string type;
  bool upper = true;
  for (const char c : name) {
    if (c == '-') {
      upper = true;
      continue;
    }
    type += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return type;
}

namespace detail {

/// A double as C++ source: 15 significant digits (enough for any table a URDF writes, which
/// rounds to far fewer, and free of the last-bit noise of rpy round trips), as a literal that
/// reads as a double.
inline std::string cpp_double(double value) {
  if (value == 0.0) return "0.0";
  char text[40];
  std::snprintf(text, sizeof text, "%.15g", value);
  std::string s(text);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

inline std::string cpp_vec(const Vec3& v) {
  return "{" + cpp_double(v.x()) + ", " + cpp_double(v.y()) + ", " + cpp_double(v.z()) + "}";
}

inline std::string cpp_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// An `Origin{...}` initialiser for `pose`; `{}` for the identity.
inline std::string cpp_origin(const Pose& pose) {
  const Origin o = origin_of(pose);
  const bool at_zero = o.xyz == std::array<double, 3>{0.0, 0.0, 0.0};
  const bool unturned = std::abs(o.rpy[0]) + std::abs(o.rpy[1]) + std::abs(o.rpy[2]) < 1e-15;
  if (at_zero && unturned) return "{}";
  std::string s = "{";
  if (!at_zero) s += ".xyz = " + cpp_vec(to_vec3(o.xyz));
  if (!unturned) s += std::string(at_zero ? "" : ", ") + ".rpy = " + cpp_vec(to_vec3(o.rpy));
  return s + "}";
}

/// The generated hand before it is written: every table as numbers.
struct GeneratedHand {
  struct Joint {
    std::size_t urdf_joint = 0;
    std::size_t chain = 0;
    std::size_t dof = 0;
    bool prismatic = false;
    double ratio = 1.0;
    double offset = 0.0;
    Pose origin = Pose::Identity();
    Vec3 axis = Vec3::UnitZ();
    double lower = 0.0;
    double upper = 0.0;
  };
  struct Link {
    std::string name;
    std::size_t body = 0;
    long chain = -1;
    long joint = -1;
    std::vector<PlacedShape> shapes;
    /// The source of each shape's geometry, for the table: its folded link and element.
    std::vector<const UrdfGeometry*> geometry;
    std::vector<Pose> offsets;
    bool contact = true;
    bool collides_with_palm = false;
  };
  UrdfDofs dofs;
  UrdfHandLayout layout;
  std::vector<DofSpec> dof_specs;
  std::vector<std::string> dof_names;
  std::vector<bool> dof_prismatic;
  std::vector<Joint> joints;
  std::vector<Link> links;
  /// Per chain, its fingertip in its tip link's frame and that tip link's index.
  std::vector<Vec3> fingertips;
  std::vector<std::size_t> chain_tips;
  Pose approach = Pose::Identity();
  DefaultEigengrasps eigengrasps;
  double friction = 1.0;
  /// The widest gap (m) between a link and the link before it in its chain (the palm for the
  /// first) over the sampled postures, and how many postures were sampled.
  double chain_gap = 0.0;
  int gap_postures = 0;
};

inline PlacedShape urdf_placed_shape(const UrdfGeometry& geometry, const Pose& offset) {
  return std::visit(
      [&](const auto& g) -> PlacedShape {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, UrdfBox>) {
          return {Box(g.half_extents), offset};
        } else if constexpr (std::is_same_v<G, UrdfCylinder>) {
          return {Cylinder(g.radius, g.half_height), offset};
        } else if constexpr (std::is_same_v<G, UrdfSphere>) {
          return {Sphere(g.radius), offset};
        } else {
          return {ConvexPolytope(g.hull_vertices), offset};
        }
      },
      geometry);
}

/// The centre of the bounding box of `shapes` (in their common frame).
inline Vec3 shapes_centre(const std::vector<PlacedShape>& shapes) {
  Aabb box;
  for (const PlacedShape& s : shapes) box.extend(world_bounds(s.shape, s.offset));
  return 0.5 * (box.lo + box.hi);
}

/// Whether any shape of `a` (at `pose_a`) touches any of `b` (at `pose_b`).
inline bool shapes_touch(const std::vector<PlacedShape>& a, const Pose& pose_a,
                         const std::vector<PlacedShape>& b, const Pose& pose_b) {
  for (const PlacedShape& sa : a) {
    for (const PlacedShape& sb : b) {
      if (shape_gap(sa.shape, pose_a * sa.offset, sb.shape, pose_b * sb.offset) <= 0.0) return true;
    }
  }
  return false;
}

/// Every link's pose in the palm frame at `dof_values`.
inline std::vector<Pose> generated_link_poses(const UrdfHand& hand, const GeneratedHand& g,
                                              const std::vector<double>& dof_values) {
  const std::vector<Pose> urdf = urdf_link_poses(hand, g.dofs, dof_values);
  const UrdfBody& palm = g.layout.bodies[0];
  const Pose palm_in_root = urdf[palm.link];
  std::vector<Pose> poses;
  for (const GeneratedHand::Link& link : g.links) {
    poses.push_back(palm_in_root.inverse() * urdf[g.layout.bodies[link.body].link]);
  }
  return poses;
}

inline std::vector<Vec3> generated_fingertips(const UrdfHand& hand, const GeneratedHand& g,
                                              const std::vector<double>& dof_values) {
  const std::vector<Pose> poses = generated_link_poses(hand, g, dof_values);
  std::vector<Vec3> tips;
  for (std::size_t c = 0; c < g.fingertips.size(); ++c) tips.push_back(poses[g.chain_tips[c]] * g.fingertips[c]);
  return tips;
}

/// The fingertips' mean distance from `centre`.
inline double mean_distance(const std::vector<Vec3>& tips, const Vec3& centre) {
  double sum = 0.0;
  for (const Vec3& t : tips) sum += (t - centre).norm();
  return sum / static_cast<double>(tips.size());
}

/// The default closing velocity of DOF `d` (see the file comment).
inline double default_closing(const UrdfHand& hand, const GeneratedHand& g, std::size_t d) {
  std::vector<double> values(g.dofs.size());
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = 0.5 * (g.dofs.lower[k] + g.dofs.upper[k]);
  values[d] = g.dofs.lower[d];
  const std::vector<Vec3> at_lower = generated_fingertips(hand, g, values);
  values[d] = g.dofs.upper[d];
  const std::vector<Vec3> at_upper = generated_fingertips(hand, g, values);
  double moved = 0.0;
  for (std::size_t c = 0; c < at_lower.size(); ++c) moved += (at_upper[c] - at_lower[c]).norm();
  moved /= static_cast<double>(at_lower.size());
  const Vec3 palm = shapes_centre(g.links[0].shapes);
  const double delta = mean_distance(at_upper, palm) - mean_distance(at_lower, palm);
  if (!(moved > 0.0) || std::abs(delta) < 0.25 * moved) return 0.0;
  const double speed = g.dof_prismatic[d] ? 0.1 : 1.0;
  return delta < 0.0 ? speed : -speed;
}

inline Vec3 any_perpendicular(const Vec3& z) {
  const Vec3 seed = std::abs(z.x()) <= std::abs(z.y()) && std::abs(z.x()) <= std::abs(z.z())
                        ? Vec3::UnitX()
                        : (std::abs(z.y()) <= std::abs(z.z()) ? Vec3::UnitY() : Vec3::UnitZ());
  return (seed - seed.dot(z) * z).normalized();
}

/// The smallest gap (m) between any shape of `a` and any of `b`, 0 when they touch.
inline double shapes_gap(const std::vector<PlacedShape>& a, const Pose& pose_a,
                         const std::vector<PlacedShape>& b, const Pose& pose_b) {
  double gap = std::numeric_limits<double>::infinity();
  for (const PlacedShape& sa : a) {
    for (const PlacedShape& sb : b) {
      gap = std::min(gap, std::max(0.0, shape_gap(sa.shape, pose_a * sa.offset, sb.shape, pose_b * sb.offset)));
    }
  }
  return gap;
}

/// The widest gap between consecutive links of a chain over the limits, mid-range, the given
/// postures and 64 seeded random ones (`GeneratedHand::chain_gap`).
inline void measure_chain_gaps(const UrdfHand& hand, GeneratedHand& g, const std::vector<std::vector<double>>& given) {
  std::vector<std::vector<double>> postures = given;
  postures.push_back(g.dofs.lower);
  postures.push_back(g.dofs.upper);
  Rng rng(20261222);
  for (int i = 0; i < 64; ++i) {
    std::vector<double> q(g.dofs.size());
    for (std::size_t d = 0; d < q.size(); ++d) q[d] = g.dofs.lower[d] + rng.uniform() * (g.dofs.upper[d] - g.dofs.lower[d]);
    postures.push_back(q);
  }
  for (const std::vector<double>& q : postures) {
    const std::vector<Pose> poses = generated_link_poses(hand, g, q);
    for (std::size_t k = 1; k < g.links.size(); ++k) {
      std::size_t before = 0;
      for (std::size_t m = 1; m < k; ++m) {
        if (g.links[m].chain == g.links[k].chain) before = m;
      }
      g.chain_gap = std::max(g.chain_gap, shapes_gap(g.links[k].shapes, poses[k], g.links[before].shapes, poses[before]));
    }
  }
  g.gap_postures = static_cast<int>(postures.size());
}

/// Renumbers the DOFs in the order the joint table first meets them (finger by finger, each
/// from the palm outward) instead of the URDF's breadth-first order of their joints.
inline void number_dofs_by_chain(GeneratedHand& g) {
  std::vector<std::size_t> old_of_new;
  for (const GeneratedHand::Joint& row : g.joints) {
    if (std::find(old_of_new.begin(), old_of_new.end(), row.dof) == old_of_new.end()) old_of_new.push_back(row.dof);
  }
  std::vector<std::size_t> new_of_old(old_of_new.size());
  for (std::size_t d = 0; d < old_of_new.size(); ++d) new_of_old[old_of_new[d]] = d;
  for (GeneratedHand::Joint& row : g.joints) row.dof = new_of_old[row.dof];
  const GeneratedHand old = g;
  for (std::size_t d = 0; d < old_of_new.size(); ++d) {
    const std::size_t o = old_of_new[d];
    g.dof_specs[d] = old.dof_specs[o];
    g.dof_names[d] = old.dof_names[o];
    g.dof_prismatic[d] = old.dof_prismatic[o];
    g.eigengrasps.origin(static_cast<Eigen::Index>(d)) = old.eigengrasps.origin(static_cast<Eigen::Index>(o));
    g.eigengrasps.basis.row(static_cast<Eigen::Index>(d)) = old.eigengrasps.basis.row(static_cast<Eigen::Index>(o));
  }
}

/// Builds every table of the generated hand from the URDF and the configuration.
inline GeneratedHand generate_hand(const UrdfHand& hand, const HandPolicyConfig& config) {
  GeneratedHand g;
  g.dofs = urdf_dofs(hand);
  g.layout = layout_urdf_hand(hand, config.palm_link.value_or(""));
  const std::string& source = hand.source;
  if (config.friction && !(std::isfinite(*config.friction) && *config.friction >= 0.0)) {
    throw Error(source, "config: friction", "must be a finite number >= 0");
  }
  g.friction = config.friction.value_or(1.0);
  if (config.edges < 3 || config.edges > 64) throw Error(source, "config: edges", "must be 3 to 64");

  // DOFs: each independent joint, in tree order.
  for (std::size_t d = 0; d < g.dofs.size(); ++d) {
    const UrdfJoint& joint = hand.joints[g.dofs.joint_of_dof[d]];
    g.dof_names.push_back(joint.name);
    g.dof_prismatic.push_back(joint.kind == UrdfJointKind::prismatic);
  }
  for (const auto& [name, velocity] : config.closing) {
    if (std::find(g.dof_names.begin(), g.dof_names.end(), name) == g.dof_names.end()) {
      throw Error(source, "config: closing '" + name + "'", "no DOF of that name (DOFs are the independent joints)");
    }
    if (!std::isfinite(velocity)) throw Error(source, "config: closing '" + name + "'", "is not finite");
  }

  // Joints chain by chain, each chain's from the palm outward.
  std::vector<long> joint_row(hand.joints.size(), -1);
  for (std::size_t c = 0; c < g.layout.chains.size(); ++c) {
    for (const std::size_t j : g.layout.chains[c]) {
      const UrdfJoint& urdf = hand.joints[j];
      const JointCoupling& coupling = *g.dofs.coupling_of_joint[j];
      GeneratedHand::Joint row;
      row.urdf_joint = j;
      row.chain = c;
      row.dof = coupling.dof;
      row.prismatic = urdf.kind == UrdfJointKind::prismatic;
      row.ratio = coupling.multiplier;
      row.origin = g.layout.joint_origins[j];
      row.axis = urdf.axis;
      row.lower = urdf.lower - coupling.offset;
      row.upper = urdf.upper - coupling.offset;
      if (row.prismatic) {
        row.origin = row.origin * Eigen::Translation3d(coupling.offset * urdf.axis);
      } else {
        row.offset = coupling.offset;
      }
      joint_row[j] = static_cast<long>(g.joints.size());
      g.joints.push_back(row);
    }
  }

  // Links: the palm, then chain by chain from the palm outward; bodies without geometry are
  // carried by their joint but are no link.
  std::vector<std::size_t> body_order{0};
  for (std::size_t c = 0; c < g.layout.chains.size(); ++c) {
    for (const std::size_t j : g.layout.chains[c]) {
      for (std::size_t b = 1; b < g.layout.bodies.size(); ++b) {
        if (g.layout.bodies[b].joint == j) body_order.push_back(b);
      }
    }
  }
  std::set<std::string> contact_names;
  if (config.contact_links) {
    for (const std::string& name : *config.contact_links) {
      if (!urdf_link_index(hand, name)) throw Error(source, "config: contact_links '" + name + "'", "no such link");
      contact_names.insert(name);
    }
  }
  for (const std::size_t b : body_order) {
    const UrdfBody& body = g.layout.bodies[b];
    if (!body.has_geometry(hand)) continue;
    GeneratedHand::Link link;
    link.name = hand.links[body.link].name;
    link.body = b;
    if (body.joint) {
      link.chain = static_cast<long>(*body.chain);
      link.joint = joint_row[*body.joint];
    }
    link.contact = !config.contact_links;
    for (std::size_t i = 0; i < body.links.size(); ++i) {
      const UrdfLink& folded = hand.links[body.links[i]];
      if (contact_names.contains(folded.name)) link.contact = true;
      for (const UrdfCollision& collision : folded.collisions) {
        const Pose offset = body.link_poses[i] * collision.origin;
        link.shapes.push_back(urdf_placed_shape(collision.geometry, offset));
        link.geometry.push_back(&collision.geometry);
        link.offsets.push_back(offset);
      }
    }
    g.links.push_back(std::move(link));
  }
  for (std::size_t c = 0; c < g.layout.chains.size(); ++c) {
    for (std::size_t k = g.links.size(); k-- > 1;) {
      if (g.links[k].chain == static_cast<long>(c)) {
        g.chain_tips.push_back(k);
        g.fingertips.push_back(shapes_centre(g.links[k].shapes));
        break;
      }
    }
  }

  // DOF table: limits, closing direction.
  for (std::size_t d = 0; d < g.dofs.size(); ++d) {
    const auto given = config.closing.find(g.dof_names[d]);
    const double velocity = given != config.closing.end() ? given->second : default_closing(hand, g, d);
    g.dof_specs.push_back(DofSpec{{}, g.dofs.lower[d], g.dofs.upper[d], velocity, DofKind::rigid});
  }

  // Palm collisions: a link touching the palm when open or at mid-range is hinged at it.
  std::vector<double> open(g.dofs.size()), middle(g.dofs.size()), closed(g.dofs.size());
  for (std::size_t d = 0; d < g.dofs.size(); ++d) {
    const double v = g.dof_specs[d].velocity;
    middle[d] = 0.5 * (g.dofs.lower[d] + g.dofs.upper[d]);
    open[d] = v > 0.0 ? g.dofs.lower[d] : (v < 0.0 ? g.dofs.upper[d] : middle[d]);
    closed[d] = v > 0.0 ? g.dofs.upper[d] : (v < 0.0 ? g.dofs.lower[d] : middle[d]);
  }
  const std::vector<Pose> open_poses = generated_link_poses(hand, g, open);
  const std::vector<Pose> middle_poses = generated_link_poses(hand, g, middle);
  for (std::size_t k = 1; k < g.links.size(); ++k) {
    g.links[k].collides_with_palm =
        !shapes_touch(g.links[k].shapes, open_poses[k], g.links[0].shapes, open_poses[0]) &&
        !shapes_touch(g.links[k].shapes, middle_poses[k], g.links[0].shapes, middle_poses[0]);
  }

  measure_chain_gaps(hand, g, {open, middle, closed});

  // Approach: from the palm's centre toward the closed fingertips' centroid unless given.
  const Vec3 palm_centre = shapes_centre(g.links[0].shapes);
  Vec3 approach = Vec3::Zero();
  if (config.approach) {
    approach = *config.approach;
    if (!approach.allFinite() || !(approach.norm() > 1e-12)) {
      throw Error(source, "config: approach", "must be a finite, non-zero vector");
    }
  } else {
    for (const Vec3& tip : generated_fingertips(hand, g, closed)) approach += tip - palm_centre;
    if (!(approach.norm() > 1e-9)) {
      throw Error(source, "robot '" + hand.name + "'",
                  "the closed fingertips' centroid is at the palm's centre, so no approach direction "
                  "follows from the geometry: give \"approach\" in the config");
    }
  }
  const Vec3 z = approach.normalized();
  double front = -std::numeric_limits<double>::infinity();
  for (const PlacedShape& s : g.links[0].shapes) {
    const Vec3 farthest = std::visit([&](const auto& shape) { return shape.support(s.offset.linear().transpose() * z); }, s.shape);
    front = std::max(front, (s.offset * farthest).dot(z));
  }
  g.approach.linear().col(2) = z;
  g.approach.linear().col(0) = any_perpendicular(z);
  g.approach.linear().col(1) = z.cross(g.approach.linear().col(0));
  g.approach.translation() = palm_centre + (front - palm_centre.dot(z)) * z;

  // Eigengrasps.
  if (config.eigengrasps) {
    const EigengraspTable& table = *config.eigengrasps;
    const std::size_t n = g.dofs.size();
    if (table.vectors.empty()) throw Error(source, "config: eigengrasps", "needs at least one vector");
    if (table.vectors.size() > n) throw Error(source, "config: eigengrasps", "has more vectors than the hand has DOFs");
    if (table.origin.size() != n) {
      throw Error(source, "config: eigengrasps origin",
                  "has " + std::to_string(table.origin.size()) + " values for " + std::to_string(n) + " DOFs");
    }
    g.eigengrasps.basis.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(table.vectors.size()));
    g.eigengrasps.origin.resize(static_cast<Eigen::Index>(n));
    for (std::size_t e = 0; e < table.vectors.size(); ++e) {
      if (table.vectors[e].size() != n) {
        throw Error(source, "config: eigengrasp " + std::to_string(e),
                    "has " + std::to_string(table.vectors[e].size()) + " values for " + std::to_string(n) + " DOFs");
      }
      for (std::size_t d = 0; d < n; ++d) g.eigengrasps.basis(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(e)) = table.vectors[e][d];
      const double norm = g.eigengrasps.basis.col(static_cast<Eigen::Index>(e)).norm();
      if (!std::isfinite(norm) || !(norm > 1e-12)) throw Error(source, "config: eigengrasp " + std::to_string(e), "must be finite and non-zero");
      g.eigengrasps.basis.col(static_cast<Eigen::Index>(e)) /= norm;
    }
    for (std::size_t d = 0; d < n; ++d) {
      if (!std::isfinite(table.origin[d])) throw Error(source, "config: eigengrasps origin", "is not finite");
      g.eigengrasps.origin(static_cast<Eigen::Index>(d)) = table.origin[d];
    }
  } else {
    g.eigengrasps = default_eigengrasps(g.dof_specs);
  }
  number_dofs_by_chain(g);
  return g;
}

inline std::string cpp_shape(const UrdfGeometry& geometry, const Pose& offset, const std::string& hull_table) {
  const std::string origin = cpp_origin(offset);
  const std::string at = origin == "{}" ? "" : ", " + origin;
  return std::visit(
      [&](const auto& shape) -> std::string {
        using G = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<G, UrdfBox>) {
          return "box_at(" + cpp_vec(shape.half_extents) + at + ")";
        } else if constexpr (std::is_same_v<G, UrdfCylinder>) {
          return "cylinder_at(" + cpp_double(shape.radius) + ", " + cpp_double(shape.half_height) + at + ")";
        } else if constexpr (std::is_same_v<G, UrdfSphere>) {
          return "sphere_at(" + cpp_double(shape.radius) + at + ")";
        } else {
          return "hull_at(" + hull_table + at + ")";
        }
      },
      geometry);
}

/// The header text of `g`.
inline std::string write_generated_hand(const UrdfHand& hand, const GeneratedHand& g,
                                        const HandPolicyConfig& config, const HandPolicyIdentity& id) {
  const std::string type = hand_policy_type_name(id.name);
  const std::size_t dof = g.dofs.size();
  const auto eigen_dim = static_cast<std::size_t>(g.eigengrasps.basis.cols());
  std::string s;
  s += "#pragma once\n/// \\file\n";
  s += "/// The hand `" + id.name + "` (robot '" + hand.name + "'), a hand policy generated by "
       "`graspdb hand-policy`: do not edit, regenerate.\n";
  for (const std::string& line : id.provenance) s += "/// " + line + "\n";
  s += "/// " + std::to_string(dof) + (dof == 1 ? " DOF" : " DOFs") + " (the URDF's independent joints), " +
       std::to_string(g.joints.size()) + " joints, " + std::to_string(g.links.size()) +
       " links, " + std::to_string(g.layout.chains.size()) + " chains; metres and radians.\n\n";
  s += "#include <array>\n#include <string_view>\n#include <vector>\n\n#include <Eigen/Core>\n\n";
  s += config.contact == ContactKind::soft ? "#include \"graspdb/contact/soft_finger.hpp\"\n"
                                           : "#include \"graspdb/contact/point_with_friction.hpp\"\n";
  s += "#include \"graspdb/hand/concepts.hpp\"\n#include \"graspdb/hand/placement.hpp\"\n"
       "#include \"graspdb/hand/shape_tables.hpp\"\n#include \"graspdb/hand/spec.hpp\"\n\n";
  s += "namespace graspdb {\n\n";
  s += "struct " + type + " {\n";
  const std::string edges = std::to_string(config.edges);
  s += config.contact == ContactKind::soft ? "  using contact_model = SoftFinger<" + edges + ">;\n"
                                           : "  using contact_model = PointWithFriction<" + edges + ">;\n";
  s += "\n  static constexpr std::string_view name = " + cpp_string(id.name) + ";\n";
  s += "  static constexpr int dof = " + std::to_string(dof) + ";\n";
  s += "  static constexpr int eigengrasp_dim = " + std::to_string(eigen_dim) + ";\n";
  s += "  static constexpr int joint_count = " + std::to_string(g.joints.size()) + ";\n";
  s += "  static constexpr int chain_count = " + std::to_string(g.layout.chains.size()) + ";\n";
  s += "  static constexpr int link_count = " + std::to_string(g.links.size()) + ";\n\n";

  s += "  /// Name, limits, autograsp's closing velocity, kind.\n";
  s += "  static constexpr std::array<DofSpec, dof> dofs{{\n";
  for (std::size_t d = 0; d < dof; ++d) {
    const DofSpec& spec = g.dof_specs[d];
    s += "      {" + cpp_string(g.dof_names[d]) + ", " + cpp_double(spec.lower) + ", " + cpp_double(spec.upper) +
         ", " + cpp_double(spec.velocity) + ", DofKind::rigid},\n";
  }
  s += "  }};\n\n";

  s += "  /// Chain by chain from the palm outward: name, chain, DOF, origin (in the previous link's\n"
       "  /// frame), axis, limits on ratio * q, ratio and offset (a <mimic>'s multiplier and offset).\n";
  s += "  static constexpr std::array<JointSpec, joint_count> joints{{\n";
  for (const GeneratedHand::Joint& row : g.joints) {
    const UrdfJoint& urdf = hand.joints[row.urdf_joint];
    std::string call = row.prismatic ? "prismatic_joint(" : "revolute_joint(";
    call += cpp_string(urdf.name) + ", " + std::to_string(row.chain) + ", " + std::to_string(row.dof) + ", " +
            cpp_origin(row.origin) + ", " + cpp_vec(row.axis) + ", {" + cpp_double(row.lower) + ", " +
            cpp_double(row.upper) + "}";
    if (row.ratio != 1.0 || row.offset != 0.0) call += ", " + cpp_double(row.ratio);
    if (row.offset != 0.0) call += ", " + cpp_double(row.offset);
    call += ")";
    s += "      " + call + ",\n";
  }
  s += "  }};\n\n";

  if (g.chain_gap > 1e-4) {
    // The battery's allowance: a quarter more than measured and 0.2 mm, rounded up to 0.1 mm.
    const double tolerance = std::ceil((1.25 * g.chain_gap + 2e-4) * 1e4) / 1e4;
    char measured[32];
    std::snprintf(measured, sizeof measured, "%.2f", 1e3 * g.chain_gap);
    s += "  /// The URDF's collision bodies leave up to " + std::string(measured) +
         " mm between a link and the one before it (over " + std::to_string(g.gap_postures) +
         " sampled postures):\n  /// the hand battery's allowance for chain contiguity.\n";
    s += "  static constexpr double chain_gap_tolerance = " + cpp_double(tolerance) + ";\n\n";
  }
  s += "  /// Every chain starts at the palm frame; its first joint's origin places it.\n";
  s += "  static constexpr std::array<ChainSpec, chain_count> chains{};\n\n";

  // Mesh hulls as point tables.
  std::vector<std::string> hull_tables;  // per shape, its point table's name (meshes only)
  std::string tables;
  int mesh_tables = 0;
  for (std::size_t k = 0; k < g.links.size(); ++k) {
    for (std::size_t i = 0; i < g.links[k].geometry.size(); ++i) {
      const auto* mesh = std::get_if<UrdfMesh>(g.links[k].geometry[i]);
      if (!mesh) {
        hull_tables.emplace_back();
        continue;
      }
      const std::string table = "hull_" + std::to_string(mesh_tables++);
      hull_tables.push_back(table);
      std::string file = mesh->path;
      if (const auto slash = file.find_last_of('/'); slash != std::string::npos) file = file.substr(slash + 1);
      tables += "  /// The convex hull of " + file + " (link '" + g.links[k].name + "'), scaled.\n";
      tables += "  static constexpr std::array<std::array<double, 3>, " + std::to_string(mesh->hull_vertices.size()) +
                "> " + table + "{{\n";
      for (const Vec3& v : mesh->hull_vertices) tables += "      " + cpp_vec(v) + ",\n";
      tables += "  }};\n";
    }
  }
  if (!tables.empty()) s += tables + "\n";

  s += "  /// Name, chain, joint, shapes (link frame), contact (the hand's contact_model), friction,\n"
       "  /// collides with the palm, counts in a grasp (when false); the palm first.\n";
  s += "  static std::vector<LinkSpec> links() {\n    return {\n";
  std::size_t shape_index = 0;
  for (const GeneratedHand::Link& link : g.links) {
    s += "        {" + cpp_string(link.name) + ", " + std::to_string(link.chain) + ", " + std::to_string(link.joint) + ",\n";
    s += "         {";
    for (std::size_t i = 0; i < link.geometry.size(); ++i) {
      s += std::string(i == 0 ? "" : ",\n          ") + cpp_shape(*link.geometry[i], link.offsets[i], hull_tables[shape_index++]);
    }
    s += "},\n";
    s += "         LinkContact::point, " + cpp_double(g.friction) + ", " + (link.collides_with_palm ? "true" : "false") +
         (link.contact ? "" : ", false") + "},\n";
  }
  s += "    };\n  }\n\n";

  s += "  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() {\n";
  s += "    Eigen::Matrix<double, dof, eigengrasp_dim> e;\n    e << ";
  for (std::size_t d = 0; d < dof; ++d) {
    for (std::size_t e = 0; e < eigen_dim; ++e) {
      s += cpp_double(g.eigengrasps.basis(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(e)));
      s += (d + 1 == dof && e + 1 == eigen_dim) ? ";\n" : ", ";
    }
  }
  s += "    return e;\n  }\n\n";
  s += "  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() {\n";
  s += "    Eigen::Matrix<double, dof, 1> o;\n    o << ";
  for (std::size_t d = 0; d < dof; ++d) {
    s += cpp_double(g.eigengrasps.origin(static_cast<Eigen::Index>(d))) + (d + 1 == dof ? ";\n" : ", ");
  }
  s += "    return o;\n  }\n\n";
  s += "  /// z: the approach direction; origin: the palm's front.\n";
  s += "  static Pose approach_frame() { return origin_pose(" + cpp_origin(g.approach) + "); }\n\n";
  s += "  /// Per chain, the centre of its last link's shapes (that link's frame).\n";
  s += "  static std::array<Vec3, chain_count> fingertips() {\n    return {";
  for (std::size_t c = 0; c < g.fingertips.size(); ++c) {
    s += std::string(c == 0 ? "" : ", ") + "Vec3" + cpp_vec(g.fingertips[c]);
  }
  s += "};\n  }\n};\n\nstatic_assert(HandModel<" + type + ">);\n\n}  // namespace graspdb\n";
  return s;
}

}  // namespace detail

/// The source of a header defining the hand policy `hand_policy_type_name(id.name)` for
/// `hand`, configured by `config`. Throws `Error` naming `hand.source` and the element or
/// configuration field when the hand cannot be mapped (urdf_hand_layout.hpp, urdf_dofs.hpp) or
/// the configuration does not fit it, and when `id.name` is not a valid hand name.
inline std::string hand_policy_source(const UrdfHand& hand, const HandPolicyConfig& config,
                                      const HandPolicyIdentity& id) {
  if (!is_hand_policy_name(id.name)) {
    throw Error(hand.source, "hand name '" + id.name + "'",
                "must be lowercase letters, digits and single '-', starting with a letter");
  }
  const detail::GeneratedHand g = detail::generate_hand(hand, config);
  return detail::write_generated_hand(hand, g, config, id);
}

}  // namespace graspdb
