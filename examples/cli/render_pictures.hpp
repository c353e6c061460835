#pragma once
// Pictures of a viewer page's grasps (`graspdb render`, and `graspdb demo` where Chromium is
// installed): the page written to a temporary file, opened in headless Chromium (chromium.hpp)
// in picture mode, one PNG screenshot per row of its grasp table.

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "chromium.hpp"
#include "grasp_result.hpp"
#include "output_directory.hpp"
#include "temporary_directory.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"

namespace graspdb::cli {

/// A picture size, in pixels.
struct PictureSize {
  int width = 800;
  int height = 600;
};

/// --size WxH: two positive integers of at most 8192 (Chromium's largest screenshot side is
/// far beyond it, a picture's use is not). Throws `UsageError` otherwise.
inline PictureSize parse_picture_size(const std::optional<std::string>& text) {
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
  explicit TemporaryPage(const std::string& html) : directory_("graspdb-render-", "the viewer page") {
    write_file_bytes(path(), html);
  }
  std::filesystem::path path() const { return directory_.path() / "page.html"; }

 private:
  TemporaryDirectory directory_;
};

/// The PNG pictures of the first `count` rows of the page's grasp table (fewer when it has
/// fewer), named as `export-grasps` names its files. A console error on the page is an
/// `Error`: a page that failed may have drawn anything.
inline std::vector<OutputFile> render_page_pictures(const std::string& chromium, const std::string& html, std::size_t count,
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

}  // namespace graspdb::cli
