#pragma once
// Command-line arguments of one `graspdb` subcommand: positionals, `--flag value` options and
// boolean switches, each declared by the subcommand before it reads them, so an unknown flag
// or a missing value is a usage error (exit 2) naming the flag.

#include <charconv>
#include <cmath>
#include <concepts>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/types.hpp"

namespace graspdb::cli {

/// Bad usage: an unknown flag, a missing or malformed value. The CLI exits with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  /// `valued` lists the flags that take a value (`--scale 2`), `switches` those that do not
  /// (`--json`). Every other `--word` is a usage error.
  Arguments(std::vector<std::string> words, std::set<std::string> valued,
            std::set<std::string> switches)
      : valued_(std::move(valued)), switches_(std::move(switches)) {
    switches_.insert("--json");
    for (std::size_t i = 0; i < words.size(); ++i) {
      const std::string& word = words[i];
      if (word.size() > 2 && word.starts_with("--")) {
        if (switches_.count(word)) {
          present_.insert(word);
        } else if (valued_.count(word)) {
          if (i + 1 >= words.size()) throw UsageError(word + " needs a value");
          values_.emplace_back(word, words[++i]);
        } else {
          throw UsageError("unknown option " + word);
        }
      } else {
        positionals_.push_back(word);
      }
    }
  }

  const std::vector<std::string>& positionals() const { return positionals_; }

  /// The single positional argument named `what` in messages.
  const std::string& positional(std::size_t index, const std::string& what) const {
    if (index >= positionals_.size()) throw UsageError("missing " + what);
    return positionals_[index];
  }

  void expect_positionals(std::size_t count) const {
    if (positionals_.size() > count) {
      throw UsageError("unexpected argument " + positionals_[count]);
    }
  }

  bool has(const std::string& flag) const {
    return present_.count(flag) > 0 || value(flag).has_value();
  }

  /// The last value given for `flag`, if any.
  std::optional<std::string> value(const std::string& flag) const {
    std::optional<std::string> found;
    for (const auto& [name, text] : values_) {
      if (name == flag) found = text;
    }
    return found;
  }

  double number(const std::string& flag, double fallback) const {
    const auto text = value(flag);
    return text ? parse_number(flag, *text) : fallback;
  }

  /// `flag` as an integer in [low, high] (`fallback` when absent); anything else is a usage
  /// error naming the flag and the range.
  template <std::integral T>
  T integer(const std::string& flag, T fallback, T low, T high) const {
    const auto text = value(flag);
    if (!text) return fallback;
    T result = 0;
    const char* end = text->data() + text->size();
    const auto [ptr, ec] = std::from_chars(text->data(), end, result);
    if (ec != std::errc() || ptr != end || result < low || result > high) {
      throw UsageError(flag + " must be an integer in [" + std::to_string(low) + ", " +
                       std::to_string(high) + "], got '" + *text + "'");
    }
    return result;
  }

  /// A comma-separated list of non-empty items, e.g. `--hands barrett-rubber,human`; nullopt
  /// when the flag is absent.
  std::optional<std::vector<std::string>> list(const std::string& flag) const {
    const auto text = value(flag);
    if (!text) return std::nullopt;
    std::vector<std::string> out;
    std::string_view rest = *text;
    while (true) {
      const auto comma = rest.find(',');
      out.emplace_back(rest.substr(0, comma));
      if (out.back().empty()) throw UsageError(flag + ": empty item in '" + *text + "'");
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    return out;
  }

  /// A comma-separated list of finite numbers, e.g. `--scales 0.75,1`; nullopt when absent.
  std::optional<std::vector<double>> number_list(const std::string& flag) const {
    const auto items = list(flag);
    if (!items) return std::nullopt;
    std::vector<double> out;
    for (const std::string& item : *items) out.push_back(parse_number(flag, item));
    return out;
  }

  /// A comma-separated list of exactly `count` numbers, e.g. `--center 0,0.1,0`.
  std::vector<double> numbers(const std::string& flag, std::size_t count,
                              std::vector<double> fallback) const {
    auto out = number_list(flag);
    if (!out) return fallback;
    if (out->size() != count) {
      throw UsageError(flag + " takes " + std::to_string(count) + " comma-separated numbers, got " +
                       std::to_string(out->size()));
    }
    return *out;
  }

  bool json() const { return has("--json"); }

 private:
  static double parse_number(const std::string& flag, const std::string& text) {
    double result = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, result);
    if (ec != std::errc() || ptr != end || !std::isfinite(result)) {
      throw UsageError(flag + ": '" + text + "' is not a finite number");
    }
    return result;
  }

  std::set<std::string> valued_;
  std::set<std::string> switches_;
  std::set<std::string> present_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> positionals_;
};

}  // namespace graspdb::cli
