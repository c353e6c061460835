// The DevTools client (examples/cli/chromium.hpp) on the hand-written pages of
// tests/data/browser/: what it evaluates, what it records, what it photographs, and how it
// fails.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "browser/browser_support.hpp"
#include "graspdb/core/error.hpp"

namespace graspdb::test {
namespace {

const std::filesystem::path browser_pages = std::filesystem::path(GRASPDB_TEST_DATA_DIR) / "browser";

class ChromiumPageTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { shared_.start(200, 100, [](cli::ChromiumPage&) {}); }
  static void TearDownTestSuite() { shared_.page.reset(); }
  void SetUp() override { GRASPDB_USE_SHARED_PAGE(shared_); }

  static cli::ChromiumPage& page() { return *shared_.page; }
  static void open(const std::string& name) { page().open(browser_pages / name); }

  static inline SharedPage shared_;
};

TEST_F(ChromiumPageTest, EvaluatesExpressionsInThePage) {
  open("clean.html");
  EXPECT_EQ(page().evaluate("document.title").text, "clean");
  EXPECT_EQ(page().evaluate("6 * 7").number, 42.0);
  const cli::JsonValue object = page().evaluate("({ list: [1, 'two'], flag: true })");
  ASSERT_NE(object.find("list"), nullptr);
  EXPECT_EQ(object.find("list")->items.at(1).text, "two");
  EXPECT_EQ(page().evaluate("undefined").kind, cli::JsonValue::Kind::null);
}

TEST_F(ChromiumPageTest, AwaitsPromises) {
  open("clean.html");
  EXPECT_EQ(page().evaluate("new Promise((resolve) => setTimeout(() => resolve('later'), 50))").text, "later");
}

TEST_F(ChromiumPageTest, CleanPageRecordsNoErrorAndNoNetworkRequest) {
  open("clean.html");
  page().evaluate("new Promise((resolve) => setTimeout(resolve, 100))");
  EXPECT_TRUE(page().console_errors().empty()) << page().console_errors().front();
  EXPECT_TRUE(page().network_requests().empty()) << page().network_requests().front();
  ASSERT_FALSE(page().requested_urls().empty());
  EXPECT_EQ(page().requested_urls().front(), "file://" + (browser_pages / "clean.html").lexically_normal().string());
}

TEST_F(ChromiumPageTest, RecordsConsoleErrors) {
  open("console_error.html");
  ASSERT_EQ(page().console_errors().size(), 1u);
  EXPECT_EQ(page().console_errors().front(), "console.error: graspdb test: console error 42");
}

TEST_F(ChromiumPageTest, RecordsUncaughtExceptions) {
  open("throws.html");
  ASSERT_EQ(page().console_errors().size(), 1u);
  EXPECT_NE(page().console_errors().front().find("uncaught Error: graspdb test: thrown while loading"),
            std::string::npos)
      << page().console_errors().front();
}

TEST_F(ChromiumPageTest, RecordsNetworkRequests) {
  open("network.html");
  page().evaluate("new Promise((resolve) => setTimeout(resolve, 100))");
  const std::vector<std::string> requests = page().network_requests();
  EXPECT_NE(std::find(requests.begin(), requests.end(), "http://127.0.0.1:9/image.png"), requests.end());
  EXPECT_NE(std::find(requests.begin(), requests.end(), "http://127.0.0.1:9/data.json"), requests.end());
  for (const std::string& url : requests) EXPECT_FALSE(url.starts_with("file:")) << url;
}

TEST_F(ChromiumPageTest, OpeningAPageForgetsThePreviousPagesRecords) {
  open("console_error.html");
  open("clean.html");
  EXPECT_TRUE(page().console_errors().empty());
}

TEST_F(ChromiumPageTest, ThrowingExpressionIsAnErrorNamingIt) {
  open("clean.html");
  try {
    page().evaluate("(() => { throw new Error('boom'); })()");
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "(() => { throw new Error('boom'); })()");
    EXPECT_NE(e.reason().find("threw: Error: boom"), std::string::npos) << e.what();
  }
}

TEST_F(ChromiumPageTest, RejectedPromiseIsAnError) {
  open("clean.html");
  EXPECT_THROW(page().evaluate("Promise.reject(new Error('refused'))"), Error);
}

TEST_F(ChromiumPageTest, MissingFileIsAnErrorNamingIt) {
  const std::filesystem::path absent = browser_pages / "absent.html";
  try {
    page().open(absent);
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), absent.string());
  }
}

TEST_F(ChromiumPageTest, ScreenshotIsAPngOfTheViewportSize) {
  open("known_colours.html");
  const auto size = png_size(page().screenshot_png());
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->first, 200u);
  EXPECT_EQ(size->second, 100u);
}

TEST_F(ChromiumPageTest, PixelShareCountsTheKnownColours) {
  open("known_colours.html");
  const std::string png = page().screenshot_png();
  EXPECT_NEAR(pixel_share(page(), png, 0.0, 10.0), 0.25, 0.01);    // red
  EXPECT_NEAR(pixel_share(page(), png, 240.0, 10.0), 0.25, 0.01);  // blue
  EXPECT_EQ(pixel_share(page(), png, 120.0, 10.0), 0.0);           // green: none; white has no hue
}

TEST(HueDegrees, OfThePrimariesAndOrange) {
  EXPECT_EQ(hue_degrees(255, 0, 0), 0.0);
  EXPECT_EQ(hue_degrees(0, 255, 0), 120.0);
  EXPECT_EQ(hue_degrees(0, 0, 255), 240.0);
  EXPECT_NEAR(hue_degrees(255, 128, 0), 30.1, 0.1);
}

/// The process ids whose parent is this process.
std::vector<int> child_processes() {
  std::vector<int> children;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(line.substr(close + 2));
    char state = 0;
    int parent = 0;
    fields >> state >> parent;
    if (parent == ::getpid()) children.push_back(std::stoi(name));
  }
  return children;
}

TEST(ChromiumLifetime, ClosingLeavesNoChildProcess) {
  const auto chromium = cli::find_chromium();
  if (!chromium) GTEST_SKIP() << chromium_missing;
  {
    cli::ChromiumPage page(*chromium, 100, 100);
    page.open(browser_pages / "clean.html");
    EXPECT_FALSE(child_processes().empty());
  }
  EXPECT_TRUE(child_processes().empty());
}

TEST(ChromiumLifetime, WaitsAreBoundedByTheTimeout) {
  const auto chromium = cli::find_chromium();
  if (!chromium) GTEST_SKIP() << chromium_missing;
  cli::ChromiumPage page(*chromium, 100, 100);
  page.open(browser_pages / "clean.html");
  page.set_timeout(std::chrono::milliseconds(500));
  const auto start = std::chrono::steady_clock::now();
  try {
    page.evaluate("new Promise(() => {})");
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_NE(e.reason().find("no answer within 0.5 s awaiting evaluating new Promise(() => {})"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3));
}

TEST(ChromiumLaunch, MissingExecutableIsAnErrorNamingIt) {
  try {
    cli::ChromiumPage page("/nonexistent/chromium", 100, 100);
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "/nonexistent/chromium");
    EXPECT_NE(e.reason().find("cannot start Chromium: No such file or directory"), std::string::npos) << e.what();
  }
}

TEST(ChromiumLaunch, BrowserThatDiesIsAnErrorWithItsStatusAndStderr) {
  const TempDir dir("fake_chromium");
  const std::filesystem::path fake = dir / "chromium";
  std::ofstream(fake) << "#!/bin/sh\necho 'fake chromium: cannot open display' >&2\nexit 3\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  try {
    cli::ChromiumPage page(fake.string(), 100, 100);
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), fake.string());
    EXPECT_NE(e.reason().find("Chromium exited with status 3"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("its stderr: fake chromium: cannot open display"), std::string::npos) << e.what();
  }
}

TEST(FindChromium, TakesGraspdbChromiumAsGiven) {
  const char* saved = std::getenv("GRASPDB_CHROMIUM");
  const std::string previous = saved ? saved : "";
  ::setenv("GRASPDB_CHROMIUM", "/opt/some/browser", 1);
  EXPECT_EQ(cli::find_chromium(), "/opt/some/browser");
  if (saved) {
    ::setenv("GRASPDB_CHROMIUM", previous.c_str(), 1);
  } else {
    ::unsetenv("GRASPDB_CHROMIUM");
  }
}

TEST(IsNetworkUrl, OnlyUrlsBeyondThePagesFiles) {
  EXPECT_TRUE(cli::is_network_url("http://127.0.0.1:9/x.png"));
  EXPECT_TRUE(cli::is_network_url("https://example.org/"));
  EXPECT_TRUE(cli::is_network_url("ws://localhost/"));
  EXPECT_FALSE(cli::is_network_url("file:///tmp/page.html"));
  EXPECT_FALSE(cli::is_network_url("data:image/png;base64,AAAA"));
  EXPECT_FALSE(cli::is_network_url("blob:file:///1234"));
  EXPECT_FALSE(cli::is_network_url("about:blank"));
}

TEST(FileUrl, PercentEncodesWhatIsNotPlainInAPath) {
  EXPECT_EQ(cli::file_url("/tmp/page-1_a.b~.html"), "file:///tmp/page-1_a.b~.html");
  EXPECT_EQ(cli::file_url("/tmp/a b/c#d%e?.html"), "file:///tmp/a%20b/c%23d%25e%3F.html");
  EXPECT_EQ(cli::file_url("/tmp/\xc3\xa9.html"), "file:///tmp/%C3%A9.html");
}

TEST_F(ChromiumPageTest, OpensAPageWhosePathNeedsEncoding) {
  const TempDir dir("chromium page");
  const std::filesystem::path odd = dir / "a b#c%d";
  std::filesystem::create_directories(odd);
  std::filesystem::copy_file(browser_pages / "clean.html", odd / "clean.html");
  page().open(odd / "clean.html");
  EXPECT_EQ(page().evaluate("document.title").text, "clean");
}

TEST(Base64, DecodesWhatItEncodes) {
  for (const std::string& bytes : {std::string(), std::string("f"), std::string("fo"), std::string("foo"),
                                  std::string("foob"), std::string("\0\xff\x80 binary", 10)}) {
    EXPECT_EQ(cli::chromium::decode_base64(test::base64_of(bytes), "test"), bytes);
  }
  EXPECT_EQ(test::base64_of("foobar"), "Zm9vYmFy");
  EXPECT_EQ(test::base64_of("fooba"), "Zm9vYmE=");
  EXPECT_EQ(cli::chromium::decode_base64("Zm8=", "test"), "fo");
}

TEST(Base64, RefusesWhatIsNotBase64) {
  EXPECT_THROW(cli::chromium::decode_base64("Zm9", "test"), Error);   // not a multiple of 4
  EXPECT_THROW(cli::chromium::decode_base64("Zm!v", "test"), Error);  // not in the alphabet
  EXPECT_THROW(cli::chromium::decode_base64("Z===", "test"), Error);  // three '='
  EXPECT_THROW(cli::chromium::decode_base64("Zg==Zm8=", "test"), Error);  // '=' inside
}

}  // namespace
}  // namespace graspdb::test
