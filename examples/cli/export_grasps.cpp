// graspdb export-grasps INPUT --format moveit|obj|ply --out DIR [--mesh FILE] [--frame ID]
// [--hand-frame ID] [--touch ID1,ID2] [--approach D] [--json]: the grasps of a result that `graspdb eigengrasp`,
// `plan` or `grasp` wrote with --json (grasp_result.hpp), for other tools.
//
// - moveit: DIR/grasps.yaml, one `moveit_msgs/Grasp` YAML document per grasp (the form
//   `rostopic echo` prints), and DIR/grasps.json, the same messages as a JSON array
//   (exchange/moveit_grasp.hpp says how each field is filled). Poses are in the frame --frame
//   (default `object`: the object frame graspdb's poses are in, metres); approach directions in
//   the palm's frame --hand-frame (default: the hand's palm link name); --touch lists the
//   objects the hand may touch (`allowed_touch_objects`); --approach D makes the approach's and
//   retreats' desired distance at least D metres (their minimum stays the checked distance).
// - obj, ply: DIR/grasp_000.obj (or .ply, binary little-endian), ... one per grasp, best first
//   as in INPUT: the object at the scale it was planned at and the hand's links posed at the
//   grasp (exchange/posed_hand_mesh.hpp), in metres in the object frame. The object's mesh is
//   the result's `mesh` (the path as it was given to the planner), or --mesh FILE.
//
// Every file is written into a new directory beside DIR first and moved into place only when
// all are written, so a failure leaves nothing half-written behind.

#include <cstdio>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "grasp_result.hpp"
#include "json.hpp"
#include "output_directory.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/exchange/moveit_grasp.hpp"
#include "graspdb/exchange/moveit_json.hpp"
#include "graspdb/exchange/moveit_yaml.hpp"
#include "graspdb/exchange/posed_hand_mesh.hpp"
#include "graspdb/geometry/io/obj.hpp"
#include "graspdb/geometry/io/ply.hpp"
#include "graspdb/hand/registry.hpp"

namespace graspdb::cli {

int run_export_grasps(const Words& words) {
  const Arguments args(words, {"--format", "--out", "--mesh", "--frame", "--hand-frame", "--touch", "--approach"}, {});
  args.expect_positionals(1);
  const std::string input = args.positional(0, "INPUT");
  const auto format = args.value("--format");
  if (!format) throw UsageError("missing --format moveit|obj|ply");
  if (*format != "moveit" && *format != "obj" && *format != "ply") {
    throw UsageError("--format must be moveit, obj or ply, got '" + *format + "'");
  }
  const auto out = args.value("--out");
  if (!out) throw UsageError("missing --out DIR");
  if (out->empty()) throw UsageError("--out must name a directory");
  MoveItOptions moveit;
  moveit.frame_id = args.value("--frame").value_or("object");
  if (moveit.frame_id.empty()) throw UsageError("--frame must not be empty");
  moveit.hand_frame_id = args.value("--hand-frame").value_or("");
  if (args.has("--touch")) moveit.allowed_touch_objects = *args.list("--touch");
  moveit.approach_standoff = args.number("--approach", 0.0);
  if (!(moveit.approach_standoff >= 0.0)) throw UsageError("--approach must be non-negative");

  const GraspResult result = read_grasp_result(input);
  std::vector<OutputFile> files;
  std::string mesh_path;
  with_hand(result.hand, [&](const auto& hand) {
    if (*format == "moveit") {
      std::vector<MoveItGrasp> messages;
      for (std::size_t i = 0; i < result.grasps.size(); ++i) {
        messages.push_back(moveit_grasp(hand, result.grasps[i], result_grasp_name(i), moveit,
                                        input + " grasps." + std::to_string(i)));
      }
      files.emplace_back("grasps.yaml", format_moveit_yaml(messages));
      files.emplace_back("grasps.json", format_moveit_json(messages));
      return 0;
    }
    if (const auto mesh = args.value("--mesh")) {
      mesh_path = *mesh;
    } else if (result.mesh) {
      mesh_path = *result.mesh;
    } else {
      throw Error(input, "mesh", "the result names no mesh: give --mesh FILE");
    }
    const TriMesh object = load_result_mesh(mesh_path, result.scale, result.rescale);
    const HandShapeMeshes meshes(hand);
    for (std::size_t i = 0; i < result.grasps.size(); ++i) {
      const TriMesh scene = grasp_scene_mesh(object, meshes, hand, result.grasps[i],
                                             input + " grasps." + std::to_string(i));
      if (*format == "obj") {
        files.emplace_back(result_grasp_name(i) + ".obj", format_obj(scene));
      } else {
        files.emplace_back(result_grasp_name(i) + ".ply", format_ply(scene));
      }
    }
    return 0;
  });
  write_output_directory(*out, files);

  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("input", input).field("format", *format).field("out", *out);
    json.field("hand", result.hand).field("grasps", result.grasps.size());
    if (!mesh_path.empty()) json.field("mesh", mesh_path).field("scale", result.scale);
    if (*format == "moveit") json.field("frame", moveit.frame_id);
    json.key("files").begin_array();
    for (const auto& [name, bytes] : files) json.value(name);
    json.end_array();
    json.end_object();
    std::printf("%s\n", json.str().c_str());
    return 0;
  }
  std::printf("wrote %zu grasps of %s as %s to %s (%zu files)\n", result.grasps.size(),
              result.hand.c_str(), format->c_str(), out->c_str(), files.size());
  return 0;
}

}  // namespace graspdb::cli
