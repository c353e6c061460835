// The page `graspdb view` writes, shown in headless Chromium: for a grasp result and for a
// database it loads without a console error or a network request, its table holds the
// input's grasps, its picture shows the object, and choosing another grasp redraws it.

#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "browser/browser_support.hpp"
#include "cli/json.hpp"
#include "cli/json_reader.hpp"

namespace graspdb::test {
namespace {

/// A viewer page written by the CLI and open in the suite's browser at 800 x 600 (the
/// default picture size of `graspdb render`), its first frame drawn.
class ViewerInChromium {
 public:
  /// The CLI's arguments for `graspdb view` (before --out), made in `scratch`.
  template <typename MakeArguments>
  void start(const MakeArguments& view_arguments) {
    shared.start(800, 600, [&](cli::ChromiumPage& page) {
      scratch = std::make_unique<TempDir>("viewer_in_chromium");
      std::vector<std::string> words = view_arguments(*scratch);
      words.insert(words.begin(), "view");
      words.push_back("--out");
      words.push_back((*scratch / "page.html").string());
      cli_output(words, *scratch);
      page.open(*scratch / "page.html");
      page.evaluate("graspdbViewer.ready.then(() => true)");
      const cli::JsonValue colour = page.evaluate("graspdbViewer.objectColor");
      object_hue = hue_degrees(colour.items.at(0).number, colour.items.at(1).number, colour.items.at(2).number);
    });
  }

  void stop() {
    shared.page.reset();
    scratch.reset();
  }

  /// The share of the viewport in the object's hue, in picture mode with row `row` selected,
  /// and the screenshot.
  std::pair<double, std::string> picture(int row) {
    cli::ChromiumPage& page = *shared.page;
    page.evaluate("graspdbViewer.setPictureMode(true)");
    page.evaluate("graspdbViewer.select(" + std::to_string(row) + ")");
    std::string png = page.screenshot_png();
    return {pixel_share(page, png, object_hue, 15.0), std::move(png)};
  }

  SharedPage shared;
  std::unique_ptr<TempDir> scratch;
  double object_hue = 0.0;
};

/// The checks every viewer page passes, as tests of a fixture `Suite` with a static
/// `viewer` (a ViewerInChromium). The picture frames the hand with the object, so a small
/// object held in it covers little of the viewport (1% for the database's first model): at
/// least 0.5% of it (2400 pixels) in the object's hue says that the object is drawn, at most
/// 90% that the picture is not the object's colour throughout.
#define GRASPDB_VIEWER_PAGE_TESTS(Suite)                                                     \
  TEST_F(Suite, LoadsWithoutConsoleErrorOrNetworkRequest) {                                  \
    cli::ChromiumPage& page = *viewer.shared.page;                                           \
    EXPECT_TRUE(page.console_errors().empty()) << page.console_errors().front();             \
    EXPECT_TRUE(page.network_requests().empty()) << page.network_requests().front();         \
  }                                                                                          \
  TEST_F(Suite, PictureShowsTheObject) {                                                     \
    const auto [share, png] = viewer.picture(0);                                             \
    const auto size = png_size(png);                                                         \
    ASSERT_TRUE(size.has_value());                                                           \
    EXPECT_EQ(*size, (std::pair<std::uint32_t, std::uint32_t>{800, 600}));                   \
    EXPECT_GT(share, 0.005) << "the object's hue " << viewer.object_hue;                     \
    EXPECT_LT(share, 0.90) << "the object's hue " << viewer.object_hue;                      \
  }                                                                                          \
  TEST_F(Suite, SelectingAnotherGraspRedrawsThePicture) {                                    \
    const auto [first_share, first] = viewer.picture(0);                                     \
    const auto [second_share, second] = viewer.picture(1);                                   \
    EXPECT_EQ(viewer.shared.page->evaluate("graspdbViewer.selected()").number, 1.0);         \
    EXPECT_NE(first, second);                                                                \
    EXPECT_NE(first_share, second_share);                                                    \
  }

class ResultPageInChromium : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::string_view(GRASPDB_CLI).empty()) return;
    viewer.start([](const TempDir& scratch) {
      result = write_sphere_result(scratch);
      return std::vector<std::string>{result.string()};
    });
  }
  static void TearDownTestSuite() { viewer.stop(); }
  void SetUp() override {
    GRASPDB_USE_CLI();
    GRASPDB_USE_SHARED_PAGE(viewer.shared);
  }

  static inline ViewerInChromium viewer;
  static inline std::filesystem::path result;
};

GRASPDB_VIEWER_PAGE_TESTS(ResultPageInChromium)

TEST_F(ResultPageInChromium, TableHasARowPerGraspOfTheResult) {
  const cli::JsonValue input = cli::read_json_file(result);
  const std::size_t grasps = input.find("grasps")->items.size();
  ASSERT_GE(grasps, 2u);
  EXPECT_EQ(viewer.shared.page->evaluate("graspdbViewer.rowCount()").number, static_cast<double>(grasps));
  EXPECT_EQ(viewer.shared.page->evaluate("graspdbViewer.graspCount()").number, static_cast<double>(grasps));
}

class DatabasePageInChromium : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::string_view(GRASPDB_CLI).empty()) return;
    viewer.start([](const TempDir& scratch) {
      database = write_small_database(scratch);
      return std::vector<std::string>{"--db", database.string()};
    });
  }
  static void TearDownTestSuite() { viewer.stop(); }
  void SetUp() override {
    GRASPDB_USE_CLI();
    GRASPDB_USE_SHARED_PAGE(viewer.shared);
  }

  static inline ViewerInChromium viewer;
  static inline std::filesystem::path database;
};

GRASPDB_VIEWER_PAGE_TESTS(DatabasePageInChromium)

TEST_F(DatabasePageInChromium, TablesHoldEveryGraspOfTheDatabase) {
  cli::ChromiumPage& page = *viewer.shared.page;
  const cli::JsonValue stats = cli::parse_json(
      cli_output({"stats", "--db", database.string(), "--json"}, *viewer.scratch), "graspdb stats");
  const cli::JsonValue choices = page.evaluate("graspdbViewer.choices()");
  ASSERT_EQ(choices.find("models")->items.size(), 2u);
  double rows = 0;
  for (const cli::JsonValue& model : choices.find("models")->items) {
    for (const cli::JsonValue& scale : choices.find("scales")->items) {
      for (const cli::JsonValue& hand : choices.find("hands")->items) {
        cli::JsonWriter call;
        call.begin_array().value(model.text).value(scale.number).value(hand.text).end_array();
        page.evaluate("graspdbViewer.choose(..." + call.str() + ")");
        rows += page.evaluate("graspdbViewer.rowCount()").number;
      }
    }
  }
  EXPECT_EQ(rows, stats.find("grasps")->number);
}

}  // namespace
}  // namespace graspdb::test
