#pragma once
/// \file
/// urdfdom behind one function: parse a URDF document into urdfdom's model, turning the
/// reasons urdfdom logs (through console_bridge) into one `graspdb::Error` that names the file
/// and, where urdfdom's message does, the element.

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <mutex>
#include <regex>
#include <string>

#include "graspdb/core/error.hpp"

namespace graspdb::detail {

/// Collects urdfdom's error messages while installed; console_bridge's handler is global, so
/// a mutex serialises the parses that install one.
class UrdfdomMessages final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& text() const noexcept { return text_; }

 private:
  std::string text_;
};

inline std::mutex& urdfdom_parse_mutex() {
  static std::mutex mutex;
  return mutex;
}

/// The error for a parse urdfdom refused with `messages`: its structural complaints become
/// "joint 'j': child link 'l' is missing" and the like; a malformed element (a number that is
/// not one, "nan" included) "joint 'j': malformed: <urdfdom's words>"; anything else (not
/// XML, no <robot>) "not a URDF file: <urdfdom's words>".
inline Error urdfdom_parse_error(const std::string& source, const std::string& messages) {
  std::smatch m;
  static const std::regex missing(
      R"((child|parent) link \[([^\]]*)\] of joint \[([^\]]*)\] not found)");
  static const std::regex two_roots(R"(Two root links found: \[([^\]]*)\] and \[([^\]]*)\])");
  if (std::regex_search(messages, m, missing)) {
    return Error(source, "joint '" + m[3].str() + "'",
                 m[1].str() + " link '" + m[2].str() + "' is missing (no <link> of that name)");
  }
  if (std::regex_search(messages, m, two_roots)) {
    return Error(
        source, "link '" + m[2].str() + "'",
        "has no parent joint, like link '" + m[1].str() + "': the links do not form one tree");
  }
  if (messages.find("No root link found") != std::string::npos) {
    return Error(source, "robot",
                 "kinematic loop: every link has a parent joint, so none is the root");
  }
  static const std::regex element(R"((joint|link)\s+\[([^\]]*)\])", std::regex::icase);
  if (std::regex_search(messages, m, element)) {
    const bool joint = m[1].str()[0] == 'j' || m[1].str()[0] == 'J';
    return Error(source, std::string(joint ? "joint '" : "link '") + m[2].str() + "'",
                 "malformed: " + messages);
  }
  return Error(source, "",
               "not a URDF file: " + (messages.empty() ? "urdfdom refused it" : messages));
}

/// urdfdom's model of the URDF document `xml`; `source` names it in errors.
inline urdf::ModelInterfaceSharedPtr parse_urdfdom_model(const std::string& xml,
                                                         const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  UrdfdomMessages messages;
  {
    const std::lock_guard<std::mutex> lock(urdfdom_parse_mutex());
    console_bridge::useOutputHandler(&messages);
    try {
      model = urdf::parseURDF(xml);
    } catch (...) {
      console_bridge::restorePreviousOutputHandler();
      throw;
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model) throw urdfdom_parse_error(source, messages.text());
  return model;
}

}  // namespace graspdb::detail
