// graspdb render INPUT --out DIR [--grasps N] [--size WxH] [--mesh FILE] [--json]
// graspdb render --db FILE [--model NAME] [--hand H] --out DIR [--grasps N] [--size WxH] [--json]
// Pictures of grasps: DIR/grasp_000.png, ... of the first N rows (default 4) of the grasp
// table of the page `graspdb view` writes for the same flags (view_page.hpp), each drawn by
// headless Chromium (chromium.hpp) with the panels hidden, so the picture is the 3D view alone
// at W x H pixels (default 800x600). The files are written all at once (output_directory.hpp).

#include <cstdio>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "output_directory.hpp"
#include "render_pictures.hpp"
#include "view_page.hpp"
#include "graspdb/core/error.hpp"

namespace graspdb::cli {

int run_render(const Words& words) {
  const Arguments args(words, {"--out", "--db", "--model", "--hand", "--mesh", "--grasps", "--size"}, {});
  const auto out = args.value("--out");
  if (!out || out->empty()) throw UsageError("missing --out DIR");
  const auto count = args.integer<std::size_t>("--grasps", 4, 1, 100000);
  const PictureSize size = parse_picture_size(args.value("--size"));
  const auto db = args.value("--db");
  const std::string input = db ? *db : args.positionals().empty() ? std::string() : args.positionals().front();
  const std::string html = view_page_from_arguments(args);
  const auto chromium = find_chromium();
  if (!chromium) {
    throw Error("Chromium", "", "not found (install Debian's chromium, or set GRASPDB_CHROMIUM)");
  }
  const std::vector<OutputFile> pictures = render_page_pictures(*chromium, html, count, size, input);
  write_output_directory(*out, pictures);

  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field(db ? "db" : "input", input).field("out", *out).field("grasps", pictures.size());
    json.key("size").begin_array().value(size.width).value(size.height).end_array();
    json.key("files").begin_array();
    for (const auto& [name, bytes] : pictures) json.value(name);
    json.end_array();
    json.end_object();
    std::printf("%s\n", json.str().c_str());
    return 0;
  }
  std::printf("wrote %zu pictures of %s (%dx%d) to %s\n", pictures.size(), input.c_str(), size.width, size.height,
              out->c_str());
  return 0;
}

}  // namespace graspdb::cli
