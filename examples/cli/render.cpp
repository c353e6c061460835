// graspdb render INPUT --out DIR [--grasps N] [--size WxH] [--mesh FILE] [--json]
// graspdb render --db FILE [--model NAME] [--hand H] --out DIR [--grasps N] [--size WxH] [--json]
// Pictures of grasps: DIR/grasp_000.png, ... of the first N rows (default 4) of the grasp
// table of the page `graspdb view` writes for the same flags (view_page.hpp), each drawn by
// headless Chromium (chromium.hpp) with the panels hidden, so the picture is the 3D view alone
// at W x H pixels (default 800x600). The files are written all at once (output_directory.hpp).

#include <stdlib.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "chromium.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "output_directory.hpp"
#include "view_page.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"

namespace graspdb::cli {

namespace {

/// A picture size, in pixels.
struct PictureSize {
  int width = 800;
  int height = 600;
};

/// --size WxH: two positive integers of at most 8192 (Chromium's largest screenshot side is
/// far beyond it, a picture's use is not). Throws `UsageError` otherwise.
PictureSize parse_picture_size(const std::optional<std::string>& text) {
  if (!text) return {};
  constexpr int largest = 8192;
  const auto x = text->find('x');
  const auto side = [&](std::string_view digits, int& out) {
    const char* end = digits.data() + digits.size();
    const auto [ptr, ec] = std::from_chars(digits.data(), end, out);
    return !digits.empty() && ec == std::errc() && ptr == end && out >= 1 && out <= largest;
  };
  PictureSize size;
  if (x == std::string::npos || !side(std::string_view(*text).substr(0, x), size.width) ||
      !side(std::string_view(*text).substr(x + 1), size.height)) {
    throw UsageError("--size must be WxH, two integers in [1, " + std::to_string(largest) + "], got '" + *text + "'");
  }
  return size;
}

/// The viewer page in a temporary directory of its own, removed with it.
class TemporaryPage {
 public:
  explicit TemporaryPage(const std::string& html) {
    std::string pattern = (std::filesystem::temp_directory_path() / "graspdb-render-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) {
      throw Error(pattern, "", "cannot create a temporary directory for the viewer page");
    }
    directory_ = pattern;
    try {
      write_file_bytes(path(), html);
    } catch (...) {
      remove();
      throw;
    }
  }
  ~TemporaryPage() { remove(); }
  TemporaryPage(const TemporaryPage&) = delete;
  TemporaryPage& operator=(const TemporaryPage&) = delete;

  std::filesystem::path path() const { return directory_ / "page.html"; }

 private:
  void remove() noexcept {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }
  std::filesystem::path directory_;
};

/// The PNG pictures of the first `count` rows of the page's grasp table (fewer when it has
/// fewer), named as `export-grasps` names its files. A console error on the page is an
/// `Error`: a page that failed may have drawn anything.
std::vector<OutputFile> render_rows(const std::string& chromium, const std::string& html, std::size_t count,
                                    PictureSize size, const std::string& input) {
  const TemporaryPage file(html);
  ChromiumPage page(chromium, size.width, size.height);
  page.open(file.path());
  page.evaluate("graspdbViewer.ready.then(() => true)");
  page.evaluate("graspdbViewer.setPictureMode(true)");
  const auto rows = static_cast<std::size_t>(page.evaluate("graspdbViewer.rowCount()").number);
  std::vector<OutputFile> pictures;
  for (std::size_t i = 0; i < std::min(count, rows); ++i) {
    page.evaluate("graspdbViewer.select(" + std::to_string(i) + ")");
    pictures.emplace_back(result_grasp_name(i) + ".png", page.screenshot_png());
  }
  if (!page.console_errors().empty()) {
    throw Error(input, "the viewer page", "failed in Chromium: " + page.console_errors().front());
  }
  return pictures;
}

}  // namespace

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
  const std::vector<OutputFile> pictures = render_rows(*chromium, html, count, size, input);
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
