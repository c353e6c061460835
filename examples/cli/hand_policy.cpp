// graspdb hand-policy HAND.urdf --name NAME [--config HAND.json] [--package NAME=DIR]
//                    --out HEADER.hpp [--depfile FILE]:
// the hand policy header of a URDF hand (graspdb/hand/urdf/hand_policy_source.hpp). The header
// names its sources by file name and FNV-1a digest (of the URDF with every mesh it reads, and
// of the configuration), so two builds from the same files write the same bytes. --depfile
// writes a Makefile rule naming every file read, for build systems (CMake's
// graspdb_add_hand) to regenerate when any of them changes; a header that already holds the
// same bytes is not rewritten.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "output_directory.hpp"

#if GRASPDB_CLI_HAS_URDFDOM
#include "hand_policy_config_json.hpp"
#include "graspdb/core/fnv1a.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/hand/urdf/hand_policy_source.hpp"
#include "graspdb/hand/urdf/read_urdf_hand.hpp"
#endif

namespace graspdb::cli {

#if GRASPDB_CLI_HAS_URDFDOM

namespace {

std::uint64_t file_digest(const std::filesystem::path& path, std::uint64_t hash = graspdb::fnv1a_offset_basis) {
  const std::vector<char> bytes = read_file_bytes(path);
  return graspdb::fnv1a(std::string_view(bytes.data(), bytes.size()), hash);
}

bool same_bytes(const std::filesystem::path& path, const std::string& text) {
  const std::vector<char> bytes = read_file_bytes(path);
  return std::string_view(bytes.data(), bytes.size()) == text;
}

/// A path for a Makefile rule: spaces, '#' and '$' escaped.
std::string make_path(const std::string& path) {
  std::string out;
  for (const char c : path) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

int run_hand_policy(const Words& words) {
  const Arguments args(words, {"--name", "--config", "--out", "--package", "--depfile"}, {});
  args.expect_positionals(1);
  const std::filesystem::path urdf = args.positional(0, "HAND.urdf");
  const auto name = args.value("--name");
  const auto out = args.value("--out");
  if (!name) throw UsageError("--name NAME is required");
  if (!out) throw UsageError("--out HEADER.hpp is required");
  if (!is_hand_policy_name(*name)) {
    throw UsageError("--name '" + *name + "': must be lowercase letters, digits and single '-', starting with a letter");
  }
  for (const std::string_view builtin : builtin_hand_names) {
    if (*name == builtin) throw UsageError("--name '" + *name + "' is a built-in hand's name");
  }
  UrdfReadOptions options;
  if (const auto packages = args.list("--package")) {
    for (const std::string& item : *packages) {
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
        throw UsageError("--package takes NAME=DIR[,NAME=DIR...], got '" + item + "'");
      }
      options.packages[item.substr(0, eq)] = item.substr(eq + 1);
    }
  }
  const UrdfHand hand = read_urdf_hand(urdf, options);
  HandPolicyConfig config;
  std::vector<std::string> inputs{urdf.string()};
  HandPolicyIdentity id{*name, {}};
  std::uint64_t hand_digest = file_digest(urdf);
  for (const UrdfLink& link : hand.links) {
    for (const UrdfCollision& collision : link.collisions) {
      if (const auto* mesh = std::get_if<UrdfMesh>(&collision.geometry)) {
        if (std::find(inputs.begin(), inputs.end(), mesh->path) != inputs.end()) continue;
        inputs.push_back(mesh->path);
        hand_digest = file_digest(mesh->path, hand_digest);
      }
    }
  }
  id.provenance.push_back("From " + urdf.filename().string() + " (FNV-1a 64 of it and its " +
                          std::to_string(inputs.size() - 1) + " collision meshes: " +
                          graspdb::hex64(hand_digest) + ")");
  if (const auto config_path = args.value("--config")) {
    config = read_hand_policy_config(*config_path);
    inputs.push_back(*config_path);
    id.provenance.push_back("with " + std::filesystem::path(*config_path).filename().string() +
                            " (FNV-1a 64: " + graspdb::hex64(file_digest(*config_path)) + ").");
  } else {
    id.provenance.push_back("with every setting at its default (no HAND.json).");
  }
  const std::string source = hand_policy_source(hand, config, id);
  // A build system names the header inside its own output folder, which may not exist yet.
  if (const std::filesystem::path parent = std::filesystem::path(*out).parent_path(); !parent.empty()) {
    std::error_code ignored;
    std::filesystem::create_directories(parent, ignored);
  }
  // The same bytes are left as they are, so a build regenerating an unchanged hand does not
  // recompile everything that includes it.
  if (!(std::filesystem::is_regular_file(*out) && same_bytes(*out, source))) write_output_file(*out, source);
  if (const auto depfile = args.value("--depfile")) {
    std::string rule = make_path(*out) + ":";
    for (const std::string& input : inputs) rule += " \\\n  " + make_path(std::filesystem::absolute(input).lexically_normal().string());
    write_output_file(*depfile, rule + "\n");
  }
  return 0;
}

#else

int run_hand_policy(const Words&) {
  throw Error("graspdb hand-policy", "",
              "this graspdb was built without urdfdom (Debian's liburdfdom-dev), which reads URDF files");
}

#endif

}  // namespace graspdb::cli
