#pragma once
/// \file
/// A `ViewerScene` as one self-contained HTML page: the viewer's script and style and the
/// three.js files it draws with are put inside it, with a Content-Security-Policy that forbids
/// every network request, so the page opens from disk with no server.
///
/// The scene travels as JSON in `<script type="application/json" id="graspdb-scene">`:
/// - `format` "graspdb-viewer", `version` 1, `title`;
/// - `models`: `name`, `center` (the point scaled versions are scaled about, m), `vertices`
///   (float32 x y z per vertex) and `triangles` (uint32 i j k per triangle, counter-clockwise
///   seen from outside);
/// - `hands`: `name` and `shapes`, each `link` and `type` with its parameters in its own frame
///   (m): `sphere` `radius`; `box` `half` (half extents); `capsule` `half_length` (on z);
///   `cylinder` `radius`, `half_height` (on z); `polytope` `points` (float32 x y z); all but
///   the sphere with `rounding`, the radius the core is grown by (the shape's margin);
/// - `sets`, one grasp table each: `model`, `scale`, `hand` (indices, scale relative to the
///   model's mesh), `grasps` (`id`, `epsilon`, `volume`, `contacts` (their count), `neighbour`
///   and `neighbour_scale` or null), `poses` (float32; per grasp, the pre-grasp's shape poses
///   then the grasp's, each x y z qx qy qz qw, shape frame into the object frame) and
///   `contacts` (float32 x y z nx ny nz mu per contact, grasps in order, inward normals).
/// Binary arrays are base64 of little-endian values; float32 keeps 0.1 um at 1 m.

#include <cctype>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/exchange/detail/base64.hpp"
#include "graspdb/exchange/detail/ros_text.hpp"
#include "graspdb/exchange/viewer_scene.hpp"

namespace graspdb {

/// The texts a page is made of: `libraries` (three.js and its example modules, in load order),
/// `notice` (their licence, repeated in the page as an HTML comment), and the viewer's own
/// `script` and `style` (examples/cli/viewer/).
struct ViewerAssets {
  std::vector<std::string_view> libraries;
  std::string_view notice;
  std::string_view script;
  std::string_view style;
};

namespace detail {

inline void json_base64_floats(std::string& out, std::string_view key, std::span<const double> values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(4 * values.size());
  append_float32s(bytes, values);
  json_key(out, key);
  out += '"';
  append_base64(out, bytes);
  out += '"';
}

inline void json_number(std::string& out, std::string_view key, double value) {
  json_key(out, key);
  append_ros_number(out, value, true);
}

inline void viewer_model_json(std::string& out, const ViewerModel& m) {
  out += '{';
  json_key(out, "name");
  append_quoted(out, m.name);
  out += ',';
  json_key(out, "center");
  json_numbers(out, std::span<const double>(m.scale_center.data(), 3));
  out += ',';
  std::vector<double> xyz;
  xyz.reserve(3 * m.mesh.vertices.size());
  for (const Vec3& v : m.mesh.vertices) xyz.insert(xyz.end(), {v.x(), v.y(), v.z()});
  json_base64_floats(out, "vertices", xyz);
  std::vector<std::uint8_t> bytes;
  bytes.reserve(12 * m.mesh.triangles.size());
  for (const Triangle& t : m.mesh.triangles) {
    for (const std::uint32_t i : t) append_le32(bytes, i);
  }
  out += ',';
  json_key(out, "triangles");
  out += '"';
  append_base64(out, bytes);
  out += "\"}";
}

inline void viewer_shape_json(std::string& out, const ViewerShape& s) {
  out += '{';
  json_key(out, "link");
  append_quoted(out, s.link);
  out += ',';
  std::visit(
      [&](const auto& shape) {
        using S = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<S, Sphere>) {
          out += "\"type\":\"sphere\",";
          json_number(out, "radius", shape.rounding());
          return;
        } else if constexpr (std::is_same_v<S, Box>) {
          out += "\"type\":\"box\",";
          json_key(out, "half");
          json_numbers(out, std::span<const double>(shape.half_extents().data(), 3));
        } else if constexpr (std::is_same_v<S, Capsule>) {
          out += "\"type\":\"capsule\",";
          json_number(out, "half_length", shape.half_length());
        } else if constexpr (std::is_same_v<S, Cylinder>) {
          out += "\"type\":\"cylinder\",";
          json_number(out, "radius", shape.radius());
          out += ',';
          json_number(out, "half_height", shape.half_height());
        } else {
          out += "\"type\":\"polytope\",";
          std::vector<double> xyz;
          for (const Vec3& v : shape.vertices()) xyz.insert(xyz.end(), {v.x(), v.y(), v.z()});
          json_base64_floats(out, "points", xyz);
        }
        out += ',';
        json_number(out, "rounding", shape.rounding());
      },
      s.shape);
  out += '}';
}

inline void append_pose7(std::vector<double>& out, const Pose& p) {
  const Quat q(p.linear());
  out.insert(out.end(), {p.translation().x(), p.translation().y(), p.translation().z(), q.x(), q.y(), q.z(), q.w()});
}

inline void viewer_set_json(std::string& out, const ViewerGraspSet& set) {
  out += '{';
  json_number(out, "model", static_cast<double>(set.model));
  out += ',';
  json_number(out, "scale", set.scale);
  out += ',';
  json_number(out, "hand", static_cast<double>(set.hand));
  out += ",\"grasps\":[";
  std::vector<double> poses;
  std::vector<double> contacts;
  for (std::size_t i = 0; i < set.grasps.size(); ++i) {
    const ViewerGrasp& g = set.grasps[i];
    if (i > 0) out += ',';
    out += '{';
    json_key(out, "id");
    append_quoted(out, g.id);
    out += ',';
    json_number(out, "epsilon", g.epsilon);
    out += ',';
    json_number(out, "volume", g.volume);
    out += ',';
    json_number(out, "contacts", static_cast<double>(g.contacts.size()));
    out += ',';
    json_key(out, "neighbour");
    if (g.neighbour.empty()) {
      out += "null";
    } else {
      append_quoted(out, g.neighbour);
    }
    out += ',';
    json_number(out, "neighbour_scale", g.neighbour_scale);
    out += '}';
    for (const Pose& p : g.pregrasp_shapes) append_pose7(poses, p);
    for (const Pose& p : g.grasp_shapes) append_pose7(poses, p);
    for (const Contact& c : g.contacts) {
      contacts.insert(contacts.end(), {c.point.x(), c.point.y(), c.point.z(), c.normal.x(), c.normal.y(),
                                       c.normal.z(), c.mu});
    }
  }
  out += "],";
  json_base64_floats(out, "poses", poses);
  out += ',';
  json_base64_floats(out, "contacts", contacts);
  out += '}';
}

/// Appends `text` with `&`, `<`, `>` and `"` as character references.
inline void append_html_text(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
}

/// Appends `json` as the body of a `<script>`: `</` becomes `<\\/`, which a JSON string reads
/// as the same characters (every `<` of graspdb's JSON is inside a string), so no name can end
/// the element early.
inline void append_json_script_body(std::string& out, std::string_view json) {
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
}

/// Appends `code` as the body of a `<script>`. Throws `Error` when it holds `</script`, which
/// would end the element early (no three.js file does).
inline void append_script_body(std::string& out, std::string_view code, std::string_view what) {
  for (std::size_t i = 0; i + 8 <= code.size(); ++i) {
    if (code[i] != '<' || code[i + 1] != '/') continue;
    std::string tag(code.substr(i + 2, 6));
    for (char& c : tag) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (tag == "script") throw Error(std::string(what), "viewer page", "its code holds '</script', which cannot go inside a page");
  }
  out += code;
}

}  // namespace detail

/// `scene` as the JSON the page embeds (see the file comment).
inline std::string viewer_scene_json(const ViewerScene& scene) {
  std::string out = "{\"format\":\"graspdb-viewer\",\"version\":1,";
  detail::json_key(out, "title");
  detail::append_quoted(out, scene.title);
  out += ",\"models\":[";
  for (std::size_t i = 0; i < scene.models.size(); ++i) {
    if (i > 0) out += ',';
    detail::viewer_model_json(out, scene.models[i]);
  }
  out += "],\"hands\":[";
  for (std::size_t i = 0; i < scene.hands.size(); ++i) {
    if (i > 0) out += ',';
    out += '{';
    detail::json_key(out, "name");
    detail::append_quoted(out, scene.hands[i].name);
    out += ",\"shapes\":[";
    for (std::size_t s = 0; s < scene.hands[i].shapes.size(); ++s) {
      if (s > 0) out += ',';
      detail::viewer_shape_json(out, scene.hands[i].shapes[s]);
    }
    out += "]}";
  }
  out += "],\"sets\":[";
  for (std::size_t i = 0; i < scene.sets.size(); ++i) {
    if (i > 0) out += ',';
    detail::viewer_set_json(out, scene.sets[i]);
  }
  out += "]}";
  return out;
}

/// The page showing `scene`, drawn with `assets`. Throws `Error` when the scene has no grasp
/// table or a table names a model or hand it does not hold.
inline std::string viewer_page_html(const ViewerScene& scene, const ViewerAssets& assets) {
  if (scene.sets.empty()) throw Error(scene.title, "viewer page", "there is nothing to show: no grasp table");
  for (const ViewerGraspSet& set : scene.sets) {
    if (set.model >= scene.models.size() || set.hand >= scene.hands.size()) {
      throw Error(scene.title, "viewer page", "a grasp table names a model or hand the scene does not hold");
    }
    for (const ViewerGrasp& g : set.grasps) {
      const std::size_t shapes = scene.hands[set.hand].shapes.size();
      if (g.pregrasp_shapes.size() != shapes || g.grasp_shapes.size() != shapes) {
        throw Error(scene.title, "viewer page grasp " + g.id, "its shape poses are not its hand's shapes");
      }
    }
  }
  std::string out;
  out.reserve(1 << 20);
  out +=
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src "
      "'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<meta name=\"generator\" content=\"graspdb view\">\n<title>";
  detail::append_html_text(out, scene.title);
  out += "</title>\n<style>\n";
  out += assets.style;
  out +=
      "</style>\n</head>\n<body>\n<div id=\"graspdb\">\n<div id=\"view\"><div id=\"legend\">"
      "<span style=\"color:#d9853b\">&#9632;</span> object &nbsp;"
      "<span style=\"color:#6f8fb8\">&#9632;</span> hand at the grasp &nbsp;"
      "<span style=\"color:#9fb4d0\">&#9633;</span> pre-grasp &nbsp;"
      "<span style=\"color:#d62828\">&#9679;</span> contacts, inward normals &nbsp;"
      "<span style=\"color:#2e9e4a\">&#9650;</span> friction cones &nbsp;&middot; drag to orbit, "
      "right-drag to pan, wheel to zoom</div></div>\n"
      "<div id=\"panel\"><header><h1 id=\"title\"></h1><div id=\"summary\"></div>\n"
      "<div class=\"row\" id=\"choose\"><select id=\"model\" aria-label=\"model\"></select>"
      "<select id=\"scale\" aria-label=\"scale\"></select><select id=\"hand\" aria-label=\"hand\"></select></div>\n"
      "<div class=\"row\"><label><input type=\"checkbox\" id=\"show-hand\"> hand</label>"
      "<label><input type=\"checkbox\" id=\"show-ghost\"> pre-grasp</label>"
      "<label><input type=\"checkbox\" id=\"show-contacts\"> contacts</label>"
      "<label><input type=\"checkbox\" id=\"show-cones\"> cones</label></div>\n"
      "<div class=\"row\"><button id=\"reset-view\">reset view</button>"
      "<button id=\"fit-object\">fit object</button></div></header>\n"
      "<div id=\"table\"><table id=\"grasps\"></table><div id=\"empty\">no grasps</div></div></div>\n"
      "</div>\n<!--\n";
  for (std::size_t i = 0; i < assets.notice.size(); ++i) {
    out += assets.notice[i];
    if (assets.notice[i] == '-' && i + 1 < assets.notice.size() && assets.notice[i + 1] == '-') out += ' ';
  }
  out += "\n-->\n";
  for (std::size_t i = 0; i < assets.libraries.size(); ++i) {
    out += "<script>\n";
    detail::append_script_body(out, assets.libraries[i], "viewer library " + std::to_string(i));
    out += "\n</script>\n";
  }
  out += "<script type=\"application/json\" id=\"graspdb-scene\">";
  detail::append_json_script_body(out, viewer_scene_json(scene));
  out += "</script>\n<script>\n";
  detail::append_script_body(out, assets.script, "viewer script");
  out += "\n</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace graspdb
