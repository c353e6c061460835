#pragma once
// The viewer page of `graspdb view` and `graspdb render`, from their shared flags: INPUT, a
// result that `graspdb eigengrasp`, `plan` or `grasp` wrote with --json (its mesh from the
// result's `mesh`, or --mesh FILE), or --db FILE with --model NAME and --hand H to show one
// model or hand of a database instead of all (exchange/viewer_scene.hpp, viewer_page.hpp).

#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "grasp_result.hpp"
#include "scaled_mesh.hpp"
#include "viewer_assets.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/database/store_grasp_source.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/exchange/viewer_page.hpp"
#include "graspdb/exchange/viewer_scene.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/database_planner.hpp"

namespace graspdb::cli {

/// The page's texts, the viewer's own and three.js's, as the CLI was built with them; nullopt
/// when it was built without three.js.
inline std::optional<ViewerAssets> built_viewer_assets() {
  namespace a = viewer_assets;
  if constexpr (!a::have_three) {
    return std::nullopt;
  } else {
    return ViewerAssets{{a::three_js, a::three_orbit_controls, a::three_convex_hull, a::three_convex_geometry},
                        a::three_notice, a::viewer_script, a::viewer_style};
  }
}

/// `built_viewer_assets()`, or an `Error` saying how to get three.js.
inline ViewerAssets viewer_assets_or_error() {
  if (auto assets = built_viewer_assets()) return *assets;
  throw Error("three.js", "graspdb view",
              "this graspdb was built without it: install Debian's libjs-three and re-run cmake");
}

/// "a, b, c" (the first `limit`, then "..."): what exists, for an error naming what does not.
inline std::string listed(const std::vector<std::string>& names, std::size_t limit = 12) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < limit; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > limit) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out.empty() ? "none" : out;
}

/// The scene of one result file (see the file comment).
inline ViewerScene result_scene(const std::string& input, const std::optional<std::string>& mesh_flag) {
  const GraspResult result = read_grasp_result(input);
  const std::string mesh_path = mesh_flag ? *mesh_flag : result.mesh.value_or("");
  if (mesh_path.empty()) throw Error(input, "mesh", "the result names no mesh: give --mesh FILE");
  ViewerScene scene;
  scene.title = std::filesystem::path(input).filename().string();
  ViewerModel model;
  model.name = std::filesystem::path(mesh_path).filename().string();
  model.mesh = load_result_mesh(mesh_path, result.scale, result.rescale);
  scene.models.push_back(std::move(model));
  ViewerGraspSet set;
  with_hand(result.hand, [&](const auto& hand) {
    scene.hands.push_back(viewer_hand(hand));
    for (std::size_t i = 0; i < result.grasps.size(); ++i) {
      ViewerGrasp g = viewer_grasp(hand, result.grasps[i], result_grasp_name(i),
                                   input + " grasps." + std::to_string(i));
      if (const auto& origin = result.origins[i]) {
        g.neighbour = origin->neighbour;
        g.neighbour_scale = origin->scale;
      }
      set.grasps.push_back(std::move(g));
    }
    return 0;
  });
  sort_by_epsilon(set.grasps);
  scene.sets.push_back(std::move(set));
  return scene;
}

/// The scene of one database plan: `hand`'s grasps `r` on `mesh` (named `model_name`), each
/// naming the neighbour and scale it came from.
template <HandModel H>
ViewerScene database_plan_scene(const Hand<H>& hand, const std::string& title, const std::string& model_name,
                                const TriMesh& mesh, const DatabasePlanResult& r) {
  ViewerScene scene;
  scene.title = title;
  scene.models.push_back({model_name, mesh, Vec3::Zero()});
  scene.hands.push_back(viewer_hand(hand));
  ViewerGraspSet set;
  for (std::size_t i = 0; i < r.grasps.size(); ++i) {
    ViewerGrasp g = viewer_grasp(hand, r.grasps[i].grasp, result_grasp_name(i), title + " grasp " + std::to_string(i));
    g.neighbour = r.grasps[i].neighbour_name;
    g.neighbour_scale = r.grasps[i].scale;
    set.grasps.push_back(std::move(g));
  }
  sort_by_epsilon(set.grasps);
  scene.sets.push_back(std::move(set));
  return scene;
}

/// The scene of a database: every model (or `model_name`'s) at every scale, for every hand (or
/// `hand_name`), one grasp table each for the pairs with grasps.
inline ViewerScene database_scene(const std::string& db, const std::optional<std::string>& model_name,
                                  const std::optional<std::string>& hand_name) {
  const SqliteStore store = SqliteStore::open(db, OpenMode::read_only);
  std::vector<OriginalModelRecord> models = store.original_models();
  std::vector<HandRecord> hands = store.hands();
  const auto names_of = [](const auto& records) {
    std::vector<std::string> out;
    for (const auto& r : records) out.push_back(r.name);
    return out;
  };
  if (model_name) {
    std::erase_if(models, [&](const OriginalModelRecord& m) { return m.name != *model_name; });
    if (models.empty()) {
      throw Error(db, "--model " + *model_name, "no such model; models: " + listed(names_of(store.original_models())));
    }
  }
  if (hand_name) {
    std::erase_if(hands, [&](const HandRecord& h) { return h.name != *hand_name; });
    if (hands.empty()) throw Error(db, "--hand " + *hand_name, "no such hand; hands: " + listed(names_of(store.hands())));
  }
  ViewerScene scene;
  scene.title = std::filesystem::path(db).filename().string() + (model_name ? " " + *model_name : "");
  for (const HandRecord& h : hands) {
    if (!is_hand_name(h.name)) throw Error(db, "hand " + h.name, "not a hand this graspdb knows");
    with_hand(h.name, [&](const auto& hand) {
      scene.hands.push_back(viewer_hand(hand));
      return 0;
    });
  }
  for (const OriginalModelRecord& m : models) {
    const std::filesystem::path file = model_geometry_file(store, m);
    ViewerModel model;
    model.name = m.name;
    try {
      model.mesh = scaled_model_mesh(load_mesh(file.string()), m.rescale, 1.0);
      model.scale_center = mass_properties(model.mesh).center_of_mass;
    } catch (const Error& e) {
      throw Error(db, "model " + m.name, "its mesh " + file.string() + ": " + e.reason());
    }
    const std::size_t model_index = scene.models.size();
    bool shown = false;
    for (const ScaledModelRecord& scaled : store.scaled_models_of(m.id)) {
      for (std::size_t h = 0; h < hands.size(); ++h) {
        const std::vector<GraspRecord> records = store.grasps(scaled.id, hands[h].id);
        if (records.empty()) continue;
        ViewerGraspSet set{model_index, scaled.scale, h, {}};
        with_hand(hands[h].name, [&](const auto& hand) {
          for (const GraspRecord& r : records) {
            set.grasps.push_back(viewer_grasp(hand, r.grasp, "grasp " + std::to_string(r.id),
                                              db + " grasp " + std::to_string(r.id)));
          }
          return 0;
        });
        sort_by_epsilon(set.grasps);
        scene.sets.push_back(std::move(set));
        shown = true;
      }
    }
    if (shown) scene.models.push_back(std::move(model));
  }
  if (scene.sets.empty()) {
    throw Error(db, (model_name ? "--model " + *model_name + " " : "") + (hand_name ? "--hand " + *hand_name : ""),
                "holds no grasps to show");
  }
  return scene;
}

/// The scene the flags name (see the file comment).
inline ViewerScene view_scene_from_arguments(const Arguments& args) {
  const auto db = args.value("--db");
  if (db) {
    if (!args.positionals().empty()) throw UsageError("give INPUT or --db FILE, not both");
    if (args.has("--mesh")) throw UsageError("--mesh is for a result INPUT; a database names its meshes");
    return database_scene(*db, args.value("--model"), args.value("--hand"));
  }
  if (args.has("--model") || args.has("--hand")) throw UsageError("--model and --hand choose within --db FILE");
  args.expect_positionals(1);
  return result_scene(args.positional(0, "INPUT"), args.value("--mesh"));
}

/// The viewer page's HTML for the flags (see the file comment). Throws `Error` / `UsageError`.
inline std::string view_page_from_arguments(const Arguments& args) {
  const ViewerAssets assets = viewer_assets_or_error();
  return viewer_page_html(view_scene_from_arguments(args), assets);
}

/// Writes `bytes` to `out` through a file beside it, renamed into place when whole. Throws
/// `Error` naming `out`.
inline void write_view_page(const std::string& out, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path path(out);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(out, "--out", "is a directory, not a page file");
  const fs::path staging = path.parent_path() / ("." + path.filename().string() + ".partial-" + std::to_string(getpid()));
  try {
    write_file_bytes(staging, bytes);
    fs::rename(staging, path);
  } catch (const Error& e) {
    fs::remove(staging, ec);
    throw Error(out, "--out", e.reason());
  } catch (const fs::filesystem_error& e) {
    fs::remove(staging, ec);
    throw Error(out, "--out", e.code().message());
  }
}

}  // namespace graspdb::cli
