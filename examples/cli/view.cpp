// graspdb view INPUT --out PAGE.html [--mesh FILE] [--json]
// graspdb view --db FILE [--model NAME] [--hand H] --out PAGE.html [--json]
// One self-contained HTML page (three.js inside, no network request) showing the object, the
// hand at each grasp with its pre-grasp as a ghost, the contacts with their inward normals and
// friction cones, and the grasps sorted by epsilon (view_page.hpp says what INPUT may be).
// The page is written beside PAGE.html and renamed into place, so a failure leaves no part.

#include <chrono>
#include <cstdio>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "view_page.hpp"
#include "graspdb/core/error.hpp"

namespace graspdb::cli {

int run_view(const Words& words) {
  const auto start = std::chrono::steady_clock::now();
  const Arguments args(words, {"--out", "--db", "--model", "--hand", "--mesh"}, {});
  const auto out = args.value("--out");
  if (!out || out->empty()) throw UsageError("missing --out PAGE.html");
  const ViewerAssets assets = viewer_assets_or_error();
  const ViewerScene scene = view_scene_from_arguments(args);
  const std::string page = viewer_page_html(scene, assets);
  write_view_page(*out, page);
  std::size_t grasps = 0;
  for (const ViewerGraspSet& set : scene.sets) grasps += set.grasps.size();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("out", *out).field("bytes", page.size()).field("models", scene.models.size());
    json.field("hands", scene.hands.size()).field("tables", scene.sets.size()).field("grasps", grasps);
    json.field("seconds", seconds);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
    return 0;
  }
  std::printf("wrote %s: %zu grasps in %zu tables (%zu models, %zu hands), %.0f KB\n", out->c_str(), grasps,
              scene.sets.size(), scene.models.size(), scene.hands.size(), static_cast<double>(page.size()) / 1024.0);
  return 0;
}

}  // namespace graspdb::cli
