#pragma once
/// \file
/// The one exception type of the toolkit. Every error names the input it concerns (a file
/// path, a CLI argument, a hand name), where in that input (line, byte offset, row) and why.

#include <stdexcept>
#include <string>
#include <utility>

namespace graspdb {

/// Thrown for bad input: malformed files, invalid arguments, corrupt databases.
/// `what()` reads "input: location: reason" (the location is left out when empty).
class Error : public std::runtime_error {
 public:
  Error(std::string input, std::string location, std::string reason)
      : std::runtime_error(compose(input, location, reason)),
        input_(std::move(input)),
        location_(std::move(location)),
        reason_(std::move(reason)) {}

  /// The input concerned: a file path, an argument name, a record.
  const std::string& input() const noexcept { return input_; }
  /// Where in the input: "line 12", "byte 84", "row 3"; empty when the input as a whole.
  const std::string& location() const noexcept { return location_; }
  /// Why the input was refused.
  const std::string& reason() const noexcept { return reason_; }

 private:
  static std::string compose(const std::string& input, const std::string& location,
                             const std::string& reason) {
    std::string message = input;
    if (!location.empty()) message += ": " + location;
    message += ": " + reason;
    return message;
  }

  std::string input_;
  std::string location_;
  std::string reason_;
};

}  // namespace graspdb
