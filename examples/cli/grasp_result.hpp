#pragma once
// A graspdb result read back: the JSON `graspdb eigengrasp`, `graspdb plan` (a `grasps` array)
// or `graspdb grasp` (one grasp at the top level) write with --json, as the hand's name, the
// mesh it was planned on (`mesh`, the path as given on the command line; `scale`, the --scale
// applied about its centre of mass, and for a database model `rescale`, its rescale factor to
// graspable size, applied first) and the grasps as `Grasp` records. Anything else is refused
// with one line naming the file and the key: a JSON that is not such a result (no `grasps`,
// `pregrasp` or `hand`), a value of the wrong type or count, an unknown hand or link.

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "json_reader.hpp"
#include "scaled_mesh.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/contact/contact.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb::cli {

/// Where a database planner's grasp came from (a `graspdb plan` grasp's `neighbour`): the
/// neighbour model's name and the scale of its version the grasp was stored on.
struct GraspOrigin {
  std::string neighbour;
  double scale = 1.0;
};

struct GraspResult {
  std::string hand;
  /// The mesh path as written in the result; nullopt when the result names none.
  std::optional<std::string> mesh;
  double scale = 1.0;
  double rescale = 1.0;
  std::vector<Grasp> grasps;
  /// Per grasp, in the same order: its origin, nullopt for a grasp no neighbour gave.
  std::vector<std::optional<GraspOrigin>> origins;
};

namespace result_reading {

/// Reads the values of one result file, each error naming the file and the key's path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const JsonValue& at, const std::string& why) const {
    throw Error(file_, key + " (line " + std::to_string(at.line) + ")", why);
  }

  const JsonValue& member(const JsonValue& object, const std::string& path, std::string_view key) const {
    const JsonValue* v = object.find(key);
    if (!v) fail(path + std::string(key), object, "missing");
    return *v;
  }

  /// The first of `keys` present (a name and its older alias).
  const JsonValue& member_of(const JsonValue& object, const std::string& path,
                             std::initializer_list<std::string_view> keys) const {
    for (const std::string_view key : keys) {
      if (const JsonValue* v = object.find(key)) return *v;
    }
    fail(path + std::string(*keys.begin()), object, "missing");
  }

  double finite(const JsonValue& v, const std::string& key) const {
    if (v.kind != JsonValue::Kind::number) fail(key, v, "expected a number");
    return v.number;
  }

  /// A number, or null for a non-finite one (JsonWriter writes NaN as null).
  double number_or_null(const JsonValue& v, const std::string& key) const {
    if (v.kind == JsonValue::Kind::null) return std::nan("");
    return finite(v, key);
  }

  std::string text(const JsonValue& v, const std::string& key) const {
    if (v.kind != JsonValue::Kind::string) fail(key, v, "expected a string");
    return v.text;
  }

  /// An array of numbers, of `count` entries unless `count` is negative.
  std::vector<double> numbers(const JsonValue& v, const std::string& key, long count) const {
    if (v.kind != JsonValue::Kind::array) fail(key, v, "expected an array of numbers");
    if (count >= 0 && v.items.size() != static_cast<std::size_t>(count)) {
      fail(key, v, "expected " + std::to_string(count) + " numbers, got " + std::to_string(v.items.size()));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      out.push_back(finite(v.items[i], key + "." + std::to_string(i)));
    }
    return out;
  }

  /// `position` and `orientation` (w x y z, normalised) of a pose object.
  Pose pose(const JsonValue& object, const std::string& path) const {
    const std::vector<double> p = numbers(member(object, path, "position"), path + "position", 3);
    const JsonValue& o = member(object, path, "orientation");
    const std::vector<double> q = numbers(o, path + "orientation", 4);
    const Quat quat(q[0], q[1], q[2], q[3]);
    if (!(quat.norm() > 1e-12)) fail(path + "orientation", o, "the quaternion is zero");
    Pose out = Pose::Identity();
    out.linear() = quat.normalized().toRotationMatrix();
    out.translation() = Vec3(p[0], p[1], p[2]);
    return out;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

template <HandModel H>
Contact read_contact(const Reader& r, const Hand<H>& hand, const JsonValue& c, const std::string& path) {
  if (c.kind != JsonValue::Kind::object) r.fail(path, c, "expected a contact object");
  const std::vector<double> p = r.numbers(r.member(c, path + ".", "point"), path + ".point", 3);
  const std::vector<double> n = r.numbers(r.member(c, path + ".", "normal"), path + ".normal", 3);
  const Vec3 normal(n[0], n[1], n[2]);
  if (!(normal.norm() > 0.0)) r.fail(path + ".normal", c, "the normal is zero");
  const double mu = r.finite(r.member(c, path + ".", "mu"), path + ".mu");
  int index = -1;
  if (const JsonValue* link = c.find("link")) {
    const std::string name = r.text(*link, path + ".link");
    for (int k = 0; k < Hand<H>::link_count; ++k) {
      if (hand.link(k).name == name) index = k;
    }
    if (index < 0) r.fail(path + ".link", *link, "hand '" + std::string(hand.name()) + "' has no link '" + name + "'");
  }
  return make_contact(Vec3(p[0], p[1], p[2]), normal, mu, index);
}

template <HandModel H>
Grasp read_grasp(const Reader& r, const Hand<H>& hand, const JsonValue& g, const std::string& path) {
  if (g.kind != JsonValue::Kind::object) r.fail(path.empty() ? "grasp" : path, g, "expected a grasp object");
  const std::string at = path.empty() ? "" : path + ".";
  Grasp out;
  out.hand = std::string(hand.name());
  const JsonValue& pre = r.member(g, at, "pregrasp");
  if (pre.kind != JsonValue::Kind::object) r.fail(at + "pregrasp", pre, "expected an object");
  out.pregrasp_pose = r.pose(pre, at + "pregrasp.");
  out.pregrasp_dofs = r.numbers(r.member_of(pre, at + "pregrasp.", {"dofs", "joints"}), at + "pregrasp.dofs", Hand<H>::dof);
  if (const JsonValue* eigen = pre.find("eigen")) {
    out.pregrasp_eigen = r.numbers(*eigen, at + "pregrasp.eigen", Hand<H>::eigengrasp_dim);
  }
  const JsonValue& closed = r.member(g, at, "grasp");
  if (closed.kind != JsonValue::Kind::object) r.fail(at + "grasp", closed, "expected an object");
  out.grasp_pose = r.pose(closed, at + "grasp.");
  out.grasp_dofs = r.numbers(r.member_of(closed, at + "grasp.", {"dofs", "joints"}), at + "grasp.dofs", Hand<H>::dof);
  out.grasp_joints = r.numbers(r.member_of(closed, at + "grasp.", {"joint_values", "joint_angles"}),
                               at + "grasp.joint_values", Hand<H>::joint_count);
  if (const JsonValue* contacts = g.find("contacts")) {
    if (contacts->kind != JsonValue::Kind::array) r.fail(at + "contacts", *contacts, "expected an array");
    for (std::size_t i = 0; i < contacts->items.size(); ++i) {
      out.contacts.push_back(read_contact(r, hand, contacts->items[i], at + "contacts." + std::to_string(i)));
    }
  }
  out.epsilon = r.number_or_null(r.member(g, at, "epsilon"), at + "epsilon");
  out.volume = r.number_or_null(r.member(g, at, "volume"), at + "volume");
  return out;
}

/// The `neighbour` of a `graspdb plan` grasp, nullopt when `g` has none.
inline std::optional<GraspOrigin> read_origin(const Reader& r, const JsonValue& g, const std::string& path) {
  const JsonValue* n = g.find("neighbour");
  if (!n) return std::nullopt;
  if (n->kind != JsonValue::Kind::object) r.fail(path + ".neighbour", *n, "expected an object");
  GraspOrigin out;
  out.neighbour = r.text(r.member(*n, path + ".neighbour.", "name"), path + ".neighbour.name");
  out.scale = r.finite(r.member(*n, path + ".neighbour.", "scale"), path + ".neighbour.scale");
  return out;
}

}  // namespace result_reading

/// The result in the JSON file at `path` (see the file comment). Throws `graspdb::Error` naming
/// the file and the key (or the line and column of a JSON syntax error).
inline GraspResult read_grasp_result(const std::string& path) {
  const JsonValue root = read_json_file(path);
  const result_reading::Reader r(path);
  const std::string what =
      "not a graspdb result (the JSON that graspdb eigengrasp, plan or grasp write with --json)";
  if (root.kind != JsonValue::Kind::object) r.fail("top level", root, "expected an object: " + what);
  const JsonValue* grasps = root.find("grasps");
  if (!grasps && !root.find("pregrasp")) r.fail("grasps", root, "missing: " + what);
  GraspResult out;
  out.hand = r.text(r.member(root, "", "hand"), "hand");
  if (!is_hand_name(out.hand)) {
    std::string known;
    for (const std::string_view n : hand_names) known += (known.empty() ? "" : ", ") + std::string(n);
    r.fail("hand", *root.find("hand"), "unknown hand '" + out.hand + "'; known hands: " + known);
  }
  if (const JsonValue* mesh = root.find("mesh")) out.mesh = r.text(*mesh, "mesh");
  if (const JsonValue* scale = root.find("scale")) {
    out.scale = r.finite(*scale, "scale");
    if (!(out.scale > 0.0)) r.fail("scale", *scale, "expected a positive scale");
  }
  if (const JsonValue* rescale = root.find("rescale")) {
    out.rescale = r.finite(*rescale, "rescale");
    if (!(out.rescale > 0.0)) r.fail("rescale", *rescale, "expected a positive rescale factor");
  }
  with_hand(out.hand, [&](const auto& hand) {
    if (grasps) {
      if (grasps->kind != JsonValue::Kind::array) r.fail("grasps", *grasps, "expected an array of grasps");
      for (std::size_t i = 0; i < grasps->items.size(); ++i) {
        const std::string path = "grasps." + std::to_string(i);
        out.grasps.push_back(result_reading::read_grasp(r, hand, grasps->items[i], path));
        out.origins.push_back(result_reading::read_origin(r, grasps->items[i], path));
      }
    } else {
      out.grasps.push_back(result_reading::read_grasp(r, hand, root, ""));
      out.origins.push_back(std::nullopt);
    }
    return 0;
  });
  return out;
}

/// "grasp_007" for grasp 7: the name `export-grasps` gives its files and MoveIt ids and
/// `view` its rows (file names and ids sort in rank order).
inline std::string result_grasp_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "grasp_%03zu", index);
  return name;
}

/// The mesh at `path` as a result's grasps were planned on it: a database model's `rescale`
/// first, then `scale`, each about the centre of mass (as `graspdb plan` and `grasp` did).
/// Throws `Error` naming `path`.
inline TriMesh load_result_mesh(const std::string& path, double scale, double rescale) {
  if (rescale == 1.0) return load_scaled_mesh(path, scale);
  try {
    return scaled_model_mesh(load_mesh(path), rescale, scale);
  } catch (const Error& e) {
    if (e.input() == path) throw;
    throw error_of(path, "at rescale " + std::to_string(rescale), e);
  }
}

}  // namespace graspdb::cli
