// `graspdb render` run as a user runs it: PNG files of the asked size, one per grasp, its
// --json report, and a one-line error when Chromium cannot be run.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "browser/browser_support.hpp"
#include "cli/json_reader.hpp"

namespace graspdb::test {
namespace {

class RenderCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::string_view(GRASPDB_CLI).empty()) return;
    scratch_ = std::make_unique<TempDir>("render_command");
    try {
      result_ = write_sphere_result(*scratch_);
    } catch (const std::exception& e) {
      failure_ = e.what();
    }
  }
  static void TearDownTestSuite() { scratch_.reset(); }
  void SetUp() override {
    GRASPDB_USE_CLI();
    if (!failure_.empty()) FAIL() << failure_;
  }

  static inline std::unique_ptr<TempDir> scratch_;
  static inline std::filesystem::path result_;
  static inline std::string failure_;
};

TEST_F(RenderCommand, WritesAPngOfTheAskedSizePerGrasp) {
  if (!cli::find_chromium()) GTEST_SKIP() << chromium_missing;
  const std::filesystem::path out = *scratch_ / "pictures";
  const CliRun run = run_cli({"render", result_.string(), "--out", out.string(), "--grasps", "2", "--size",
                              "320x240", "--json"},
                             *scratch_);
  ASSERT_EQ(run.status, 0) << run.err;
  const cli::JsonValue report = cli::parse_json(run.out, "graspdb render --json");
  EXPECT_EQ(report.find("input")->text, result_.string());
  EXPECT_EQ(report.find("grasps")->number, 2.0);
  ASSERT_EQ(report.find("size")->items.size(), 2u);
  EXPECT_EQ(report.find("size")->items[0].number, 320.0);
  EXPECT_EQ(report.find("size")->items[1].number, 240.0);
  const std::vector<std::string> names{"grasp_000.png", "grasp_001.png"};
  ASSERT_EQ(report.find("files")->items.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(report.find("files")->items[i].text, names[i]);
    const auto size = png_size(file_text(out / names[i]));
    ASSERT_TRUE(size.has_value()) << names[i] << " is not a PNG";
    EXPECT_EQ(*size, (std::pair<std::uint32_t, std::uint32_t>{320, 240})) << names[i];
  }
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(out)) ++files;
  EXPECT_EQ(files, names.size());
}

TEST_F(RenderCommand, ChromiumThatCannotBeRunIsAOneLineErrorAndNoOutput) {
  const std::filesystem::path out = *scratch_ / "never";
  const CliRun run = run_cli({"render", result_.string(), "--out", out.string()}, *scratch_,
                             {"GRASPDB_CHROMIUM=/nonexistent/chromium"});
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "graspdb render: /nonexistent/chromium: cannot start Chromium: No such file or directory\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(RenderCommand, NoChromiumOnPathIsAOneLineError) {
  const CliRun run = run_cli({"render", result_.string(), "--out", (*scratch_ / "never").string()}, *scratch_,
                             {"GRASPDB_CHROMIUM=", "PATH=/nonexistent"});
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err,
            "graspdb render: Chromium: not found (install Debian's chromium, or set GRASPDB_CHROMIUM)\n");
}

TEST_F(RenderCommand, SizeMustBeTwoPositiveIntegers) {
  for (const char* size : {"0x600", "800x", "800", "800x600x2", "-1x5", "8193x600", "axb"}) {
    const CliRun run = run_cli({"render", result_.string(), "--out", (*scratch_ / "never").string(), "--size", size},
                               *scratch_);
    EXPECT_EQ(run.status, 2) << size;
    EXPECT_NE(run.err.find("--size must be WxH, two integers in [1, 8192], got '" + std::string(size) + "'"),
              std::string::npos)
        << run.err;
  }
}

}  // namespace
}  // namespace graspdb::test
