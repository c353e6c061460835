#pragma once
// What the browser tests share: finding Chromium (a test without it is skipped, saying so),
// one page per suite, the share of a screenshot's pixels of a hue (counted by the browser,
// which decodes the PNG), a PNG's size from its header, and running the built CLI.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <iterator>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cli/chromium.hpp"
#include "graspdb/exchange/detail/base64.hpp"
#include "support/temp_dir.hpp"

extern char** environ;

#ifndef GRASPDB_CLI
#define GRASPDB_CLI ""  // built without the CLI: the tests that run it skip
#endif

namespace graspdb::test {

inline constexpr const char* chromium_missing =
    "Chromium not found: install Debian's chromium or set GRASPDB_CHROMIUM (CI always has it)";

/// The headless page a suite shares, opened once in SetUpTestSuite: its tests skip when there
/// is no Chromium and fail with the reason when it could not be set up.
struct SharedPage {
  std::unique_ptr<cli::ChromiumPage> page;
  std::string failure;  // why the page could not be set up, or empty

  /// Starts Chromium at `width` x `height` and runs `setup` on the page; nothing without Chromium.
  template <typename Setup>
  void start(int width, int height, const Setup& setup) {
    const auto chromium = cli::find_chromium();
    if (!chromium) return;
    try {
      page = std::make_unique<cli::ChromiumPage>(*chromium, width, height);
      setup(*page);
    } catch (const std::exception& e) {
      failure = e.what();
    }
  }
};

/// In a fixture's SetUp: skips without Chromium, fails when the shared page could not be set up.
#define GRASPDB_USE_SHARED_PAGE(shared)                                   \
  do {                                                                    \
    if (!(shared).failure.empty()) FAIL() << (shared).failure;            \
    if (!(shared).page) GTEST_SKIP() << ::graspdb::test::chromium_missing; \
  } while (false)

/// The hue of an RGB colour (0-255 components), in degrees [0, 360).
inline double hue_degrees(double r, double g, double b) {
  const double max = std::max({r, g, b});
  const double delta = max - std::min({r, g, b});
  if (delta == 0.0) return 0.0;
  double sector = max == r ? std::fmod((g - b) / delta, 6.0) : max == g ? (b - r) / delta + 2.0 : (r - g) / delta + 4.0;
  return std::fmod(sector * 60.0 + 360.0, 360.0);
}

/// `bytes` as base64, written by the library's encoder (exchange/detail/base64.hpp).
inline std::string base64_of(std::string_view bytes) {
  std::string out;
  graspdb::detail::append_base64(out, std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  return out;
}

/// The share of the pixels of the PNG `png` whose hue is within `tolerance` degrees of `hue`
/// (pixels that are nearly grey or nearly black, with no clear hue, never count). The page
/// decodes it: the PNG becomes an image from a `data:` URL, drawn into a canvas, counted.
inline double pixel_share(cli::ChromiumPage& page, const std::string& png, double hue, double tolerance) {
  const std::string script = R"JS((async () => {
  const image = new Image();
  image.src = 'data:image/png;base64,)JS" + test::base64_of(png) + R"JS(';
  await image.decode();
  const canvas = document.createElement('canvas');
  canvas.width = image.width;
  canvas.height = image.height;
  const context = canvas.getContext('2d');
  context.drawImage(image, 0, 0);
  const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
  let matching = 0;
  for (let i = 0; i < pixels.length; i += 4) {
    const r = pixels[i], g = pixels[i + 1], b = pixels[i + 2];
    const max = Math.max(r, g, b), delta = max - Math.min(r, g, b);
    if (max < 25 || delta < 0.25 * max) continue;
    const sector = max === r ? ((g - b) / delta + 6) % 6 : max === g ? (b - r) / delta + 2 : (r - g) / delta + 4;
    const off = Math.abs(sector * 60 - )JS" + std::to_string(hue) + R"JS();
    if (Math.min(off, 360 - off) <= )JS" + std::to_string(tolerance) + R"JS() ++matching;
  }
  return matching / (canvas.width * canvas.height);
})())JS";
  return page.evaluate(script).number;
}

/// The width and height in a PNG's header (IHDR), or nullopt when `bytes` is not a PNG.
inline std::optional<std::pair<std::uint32_t, std::uint32_t>> png_size(const std::string& bytes) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.size() < 24 || bytes.compare(0, 8, signature) != 0 || bytes.compare(12, 4, "IHDR") != 0) {
    return std::nullopt;
  }
  const auto big_endian = [&](std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i) value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
    return value;
  };
  return std::pair{big_endian(16), big_endian(20)};
}

inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// What a run of the CLI printed and its exit status.
struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs the built CLI with `words` (stdout and stderr through files in `scratch`), in this
/// process's environment with the `NAME=value` entries of `variables` put in (replacing any
/// of the same names).
inline CliRun run_cli(const std::vector<std::string>& words, const TempDir& scratch,
                      const std::vector<std::string>& variables = {}) {
  std::vector<std::string> argv_text{GRASPDB_CLI};
  argv_text.insert(argv_text.end(), words.begin(), words.end());
  std::vector<char*> argv;
  for (std::string& word : argv_text) argv.push_back(word.data());
  argv.push_back(nullptr);
  const auto replaced = [&](std::string_view entry) {
    return std::any_of(variables.begin(), variables.end(), [&](const std::string& v) {
      const auto name = v.substr(0, v.find('=') + 1);
      return entry.starts_with(name);
    });
  };
  std::vector<std::string> environment_text = variables;
  for (char** entry = environ; *entry; ++entry) {
    if (!replaced(*entry)) environment_text.push_back(*entry);
  }
  std::vector<char*> environment;
  for (std::string& variable : environment_text) environment.push_back(variable.data());
  environment.push_back(nullptr);

  const std::string out_path = (scratch / "cli.out").string();
  const std::string err_path = (scratch / "cli.err").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  CliRun run;
  const int spawned = posix_spawn(&pid, GRASPDB_CLI, &actions, nullptr, argv.data(), environment.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    run.err = "cannot start " + std::string(GRASPDB_CLI);
    return run;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = file_text(out_path);
  run.err = file_text(err_path);
  return run;
}

/// Skips a test when the CLI was not built with the tests.
#define GRASPDB_USE_CLI()                                                        \
  do {                                                                           \
    if (std::string_view(GRASPDB_CLI).empty()) GTEST_SKIP() << "built without the graspdb CLI"; \
  } while (false)

/// Runs the CLI and returns its stdout, throwing with its stderr when it fails.
inline std::string cli_output(const std::vector<std::string>& words, const TempDir& scratch) {
  const CliRun run = run_cli(words, scratch);
  if (run.status != 0) {
    std::string command = "graspdb";
    for (const std::string& word : words) command += " " + word;
    throw std::runtime_error(command + ": exit " + std::to_string(run.status) + ": " + run.err);
  }
  return run.out;
}

/// A result of three eigengrasp grasps of the bundled sphere (0.08 m), written into `dir`
/// (about a second).
inline std::filesystem::path write_sphere_result(const TempDir& dir) {
  const std::filesystem::path result = dir / "sphere.json";
  std::ofstream(result) << cli_output({"eigengrasp", GRASPDB_EXAMPLES_DATA_DIR "/sphere.off", "--scale", "0.08",
                                       "--hand", "barrett-rubber", "--grasps", "3", "--seed", "3", "--no-polish",
                                       "--json"},
                                      dir);
  return result;
}

/// A database of two generated models at one scale, two Barrett grasps each, written into
/// `dir` (about two seconds).
inline std::filesystem::path write_small_database(const TempDir& dir) {
  const std::filesystem::path db = dir / "small.sqlite";
  cli_output({"generate", "--out", (dir / "models").string(), "--count", "2", "--seed", "3"}, dir);
  cli_output({"build", "--models", (dir / "models").string(), "--db", db.string(), "--hands", "barrett-rubber",
              "--scales", "1", "--grasps", "2", "--seed", "1", "--threads", "2"},
             dir);
  return db;
}

}  // namespace graspdb::test
