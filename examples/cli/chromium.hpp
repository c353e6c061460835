#pragma once
// Headless Chromium driven through the DevTools protocol, for `graspdb render` and the
// viewer page's browser tests: one browser showing one page, which is opened from a file,
// evaluated in and photographed. While waiting for any reply the page records its console
// errors and the URLs it requests, so a caller can check that a page ran cleanly and
// offline. The connection is Chromium's `--remote-debugging-pipe` (chromium/), so no port,
// WebSocket or Node.js is involved.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <unistd.h>
#include <utility>
#include <vector>

#include "chromium/base64.hpp"
#include "chromium/browser_process.hpp"
#include "chromium/devtools_connection.hpp"
#include "json.hpp"
#include "json_reader.hpp"
#include "graspdb/core/error.hpp"

namespace graspdb::cli {

/// The Chromium to run: the `GRASPDB_CHROMIUM` environment variable when set (taken as given,
/// so a wrong path is reported when it is run), else the first of `chromium`,
/// `chromium-browser` and `google-chrome` found on PATH; nullopt when there is none.
inline std::optional<std::string> find_chromium() {
  if (const char* chosen = std::getenv("GRASPDB_CHROMIUM"); chosen && *chosen) return chosen;
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    std::string_view rest = path;
    while (true) {
      const auto colon = rest.find(':');
      const std::filesystem::path candidate =
          std::filesystem::path(rest.substr(0, colon).empty() ? "." : rest.substr(0, colon)) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  return std::nullopt;
}

/// Whether `url` reaches beyond the page's own files: anything but a `file:`, `data:`,
/// `blob:` or `about:` URL.
inline bool is_network_url(std::string_view url) {
  for (std::string_view local : {"file:", "data:", "blob:", "about:"}) {
    if (url.starts_with(local)) return false;
  }
  return true;
}

/// The `file://` URL of the absolute path `path`, its bytes other than letters, digits, `/`
/// and `-._~` percent-encoded (a space, `#` or `%` in a directory name stays part of the path).
inline std::string file_url(const std::filesystem::path& path) {
  constexpr char hex[] = "0123456789ABCDEF";
  std::string url = "file://";
  for (const char c : path.string()) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte >= 'a' && byte <= 'z') || (byte >= 'A' && byte <= 'Z') || (byte >= '0' && byte <= '9') ||
        std::string_view("/-._~").find(c) != std::string_view::npos) {
      url += c;
    } else {
      url += '%';
      url += hex[byte >> 4];
      url += hex[byte & 15];
    }
  }
  return url;
}

/// One headless Chromium with one page (tab) of a fixed viewport size. Every wait for the
/// browser is bounded by the timeout given; the destructor closes the browser and reaps it
/// (killing it if it does not close), and removes its temporary profile.
class ChromiumPage {
 public:
  /// Starts `executable` and opens an empty page of `width` x `height` CSS pixels (device
  /// scale 1, so screenshots have exactly that size). Throws `Error` when Chromium cannot be
  /// started or does not answer.
  ChromiumPage(const std::string& executable, int width, int height,
               std::chrono::milliseconds timeout = std::chrono::seconds(30))
      : process_(executable, chromium::headless_flags()), connection_(process_.socket()), timeout_(timeout) {
    const JsonValue target = call("Target.createTarget", "a new page", false,
                                  [](JsonWriter& p) { p.field("url", "about:blank"); });
    const std::string target_id = text_at(target, "targetId", "Target.createTarget");
    const JsonValue attached = call("Target.attachToTarget", "the new page", false, [&](JsonWriter& p) {
      p.field("targetId", target_id).field("flatten", true);
    });
    session_ = text_at(attached, "sessionId", "Target.attachToTarget");
    for (const char* domain : {"Page.enable", "Runtime.enable", "Log.enable", "Network.enable"}) {
      call(domain, "the new page", true, [](JsonWriter&) {});
    }
    call("Emulation.setDeviceMetricsOverride", "the new page", true, [&](JsonWriter& p) {
      p.field("width", width).field("height", height).field("deviceScaleFactor", 1).field("mobile", false);
    });
  }

  ~ChromiumPage() {
    try {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
      if (send("Browser.close", false, [](JsonWriter&) {})) {
        while (connection_.receive(deadline).kind == chromium::Incoming::Kind::message) {
        }
      }
    } catch (...) {
      // Closing is best effort: the process is ended below either way.
    }
    process_.stop(std::chrono::seconds(3));
  }

  ChromiumPage(const ChromiumPage&) = delete;
  ChromiumPage& operator=(const ChromiumPage&) = delete;

  /// Navigates to the file `html` and waits for its load event; the console errors and URLs
  /// recorded are from then on this page's. Throws `Error` naming the file when Chromium
  /// cannot load it.
  void open(const std::filesystem::path& html) {
    page_ = std::filesystem::absolute(html).lexically_normal().string();
    loaded_ = false;
    console_errors_.clear();
    requested_urls_.clear();
    const JsonValue navigated = call("Page.navigate", "loading the page", true,
                                     [&](JsonWriter& p) { p.field("url", file_url(page_)); });
    if (const JsonValue* failure = navigated.find("errorText")) {
      throw Error(page_, "", "Chromium cannot load it: " + failure->text);
    }
    await([&] { return loaded_; }, "its load event");
  }

  /// The value of the JavaScript `expression` evaluated in the page, after awaiting it when it
  /// is a Promise (null for undefined). Throws `Error` naming the expression when it throws or
  /// its Promise is rejected.
  JsonValue evaluate(const std::string& expression) {
    const JsonValue reply = call("Runtime.evaluate", "evaluating " + excerpt(expression), true, [&](JsonWriter& p) {
      p.field("expression", expression).field("awaitPromise", true).field("returnByValue", true);
    });
    if (const JsonValue* details = reply.find("exceptionDetails")) {
      throw Error(excerpt(expression), page_, "threw: " + exception_text(*details));
    }
    const JsonValue* result = reply.find("result");
    const JsonValue* value = result ? result->find("value") : nullptr;
    return value ? *value : JsonValue{};
  }

  /// Bounds every wait from now on by `timeout`.
  void set_timeout(std::chrono::milliseconds timeout) { timeout_ = timeout; }

  /// The PNG bytes of the viewport as it is drawn now.
  std::string screenshot_png() {
    const JsonValue shot = call("Page.captureScreenshot", "a screenshot", true,
                                [](JsonWriter& p) { p.field("format", "png"); });
    return chromium::decode_base64(text_at(shot, "data", "Page.captureScreenshot"), "a screenshot of " + page_);
  }

  /// The page's console errors and failed assertions, uncaught exceptions and the browser's
  /// error log entries (a resource that failed to load), each as one line, oldest first.
  const std::vector<std::string>& console_errors() const { return console_errors_; }

  /// Every URL the page requested, its own file and `data:` URLs included, oldest first.
  const std::vector<std::string>& requested_urls() const { return requested_urls_; }

  /// The requested URLs that reach beyond the page's files (`is_network_url`).
  std::vector<std::string> network_requests() const {
    std::vector<std::string> network;
    for (const std::string& url : requested_urls_) {
      if (is_network_url(url)) network.push_back(url);
    }
    return network;
  }

 private:
  /// Sends a command (`session`: to the page, else to the browser) and returns its id, or -1
  /// when the browser has closed the connection.
  template <typename Params>
  long send(std::string_view method, bool session, const Params& params) {
    JsonWriter message;
    message.begin_object().field("id", static_cast<std::int64_t>(++last_id_)).field("method", method);
    if (session) message.field("sessionId", session_);
    message.key("params").begin_object();
    params(message);
    message.end_object().end_object();
    return connection_.send(message.str()) ? last_id_ : -1;
  }

  /// Sends a command and returns its reply's `result`, recording the events that come before
  /// it. `awaiting` says in errors what the reply was for.
  template <typename Params>
  JsonValue call(std::string_view method, const std::string& awaiting, bool session, const Params& params) {
    const long id = send(method, session, params);
    if (id < 0) died("sending " + std::string(method));
    std::optional<JsonValue> reply;
    await([&] { return reply.has_value(); }, awaiting + " (" + std::string(method) + ")", id, &reply);
    if (const JsonValue* error = reply->find("error")) {
      const JsonValue* message = error->find("message");
      throw Error(page_.empty() ? "Chromium" : page_, std::string(method),
                  "Chromium refused it: " + (message ? message->text : std::string("no reason given")));
    }
    const JsonValue* result = reply->find("result");
    return result ? *result : JsonValue{};
  }

  /// Handles messages until `done()` holds; the reply to command `id`, if any, goes to
  /// `reply`. Throws `Error` when the timeout passes or the browser dies first.
  template <typename Done>
  void await(const Done& done, const std::string& what, long id = -1, std::optional<JsonValue>* reply = nullptr) {
    const auto deadline = std::chrono::steady_clock::now() + timeout_;
    while (!done()) {
      chromium::Incoming incoming = connection_.receive(deadline);
      if (incoming.kind == chromium::Incoming::Kind::closed) died("awaiting " + what);
      if (incoming.kind == chromium::Incoming::Kind::timeout) {
        throw Error(page_.empty() ? "Chromium" : page_, "",
                    "no answer within " + seconds_text(timeout_) + " awaiting " + what);
      }
      const JsonValue* reply_id = incoming.message.find("id");
      if (reply && reply_id && reply_id->number == static_cast<double>(id)) {
        *reply = std::move(incoming.message);
      } else if (!reply_id) {
        record_event(incoming.message);
      }
    }
  }

  /// Records what an event tells about the page: its load, console errors, requests.
  void record_event(const JsonValue& event) {
    const JsonValue* method = event.find("method");
    const JsonValue* params = event.find("params");
    if (!method || !params) return;
    const std::string& name = method->text;
    if (name == "Page.loadEventFired") {
      loaded_ = true;
    } else if (name == "Network.requestWillBeSent") {
      if (const JsonValue* request = params->find("request")) requested_urls_.push_back(text_or(*request, "url"));
    } else if (name == "Runtime.consoleAPICalled") {
      const std::string type = text_or(*params, "type");
      if (type != "error" && type != "assert") return;
      std::string line = "console." + type + ":";
      if (const JsonValue* args = params->find("args")) {
        for (const JsonValue& arg : args->items) line += " " + remote_object_text(arg);
      }
      console_errors_.push_back(line);
    } else if (name == "Runtime.exceptionThrown") {
      if (const JsonValue* details = params->find("exceptionDetails")) {
        console_errors_.push_back("uncaught " + exception_text(*details));
      }
    } else if (name == "Log.entryAdded") {
      const JsonValue* entry = params->find("entry");
      if (!entry || text_or(*entry, "level") != "error") return;
      std::string line = text_or(*entry, "source") + ": " + text_or(*entry, "text");
      if (const std::string url = text_or(*entry, "url"); !url.empty()) line += " (" + url + ")";
      console_errors_.push_back(line);
    }
  }

  /// Chromium closed the connection: an `Error` with how it ended and its last stderr lines.
  [[noreturn]] void died(const std::string& what) {
    process_.stop(std::chrono::seconds(2));
    throw Error(process_.executable(), page_, "Chromium " + process_.exit_description() + " " + what +
                                                  "; its stderr: " + process_.stderr_tail());
  }

  static std::string text_or(const JsonValue& object, std::string_view key) {
    const JsonValue* value = object.find(key);
    return value && value->kind == JsonValue::Kind::string ? value->text : std::string();
  }

  static std::string text_at(const JsonValue& result, std::string_view key, std::string_view method) {
    const JsonValue* value = result.find(key);
    if (!value || value->kind != JsonValue::Kind::string) {
      throw Error("Chromium", std::string(method), "its reply has no \"" + std::string(key) + "\"");
    }
    return value->text;
  }

  /// A console argument (a Runtime.RemoteObject) as text: its value, else its description.
  static std::string remote_object_text(const JsonValue& object) {
    if (const JsonValue* value = object.find("value")) {
      if (value->kind == JsonValue::Kind::string) return value->text;
      if (value->kind == JsonValue::Kind::number) {
        JsonWriter number;
        number.value(value->number);
        return number.str();
      }
      if (value->kind == JsonValue::Kind::boolean) return value->boolean ? "true" : "false";
    }
    const std::string description = text_or(object, "description");
    return description.empty() ? text_or(object, "type") : description;
  }

  /// A Runtime.ExceptionDetails as one line: the exception's description (its message and
  /// stack), else the details' text.
  static std::string exception_text(const JsonValue& details) {
    std::string text;
    if (const JsonValue* exception = details.find("exception")) text = remote_object_text(*exception);
    if (text.empty()) text = text_or(details, "text");
    for (char& c : text) {
      if (c == '\n') c = ' ';
    }
    return text;
  }

  static std::string seconds_text(std::chrono::milliseconds duration) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", static_cast<double>(duration.count()) / 1000.0);
    return text;
  }

  /// The start of a long expression, for error messages.
  static std::string excerpt(const std::string& expression) {
    return expression.size() <= 80 ? expression : expression.substr(0, 77) + "...";
  }

  chromium::BrowserProcess process_;
  chromium::DevToolsConnection connection_;
  std::chrono::milliseconds timeout_;
  std::string session_;
  std::string page_;
  long last_id_ = 0;
  bool loaded_ = false;
  std::vector<std::string> console_errors_;
  std::vector<std::string> requested_urls_;
};

}  // namespace graspdb::cli
