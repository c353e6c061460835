// graspdb quality CONTACTS.csv [--contact point|soft] [--edges N] [--center x,y,z] [--radius R]
// [--json]: epsilon, volume and form closure of a set of contacts (README.md, "The graspdb CLI").
// The CSV has the header px,py,pz,nx,ny,nz,mu and one contact per row: the point, the inward
// normal (normalised here) and the friction coefficient, in the object frame.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/contact/soft_finger.hpp"
#include "graspdb/contact/wrenches.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/quality/grasp_quality.hpp"

namespace graspdb::cli {
namespace {

constexpr int min_edges = 3;
constexpr int max_edges = 32;

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  while (true) {
    const auto comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

// Read whole through read_file_bytes, so a device or an endless pipe is refused by name at its
// size limit instead of growing one line without end.
std::vector<Contact> read_contacts(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  std::string_view rest(bytes.data(), bytes.size());
  static constexpr std::string_view columns[] = {"px", "py", "pz", "nx", "ny", "nz", "mu"};
  std::vector<Contact> contacts;
  bool header = false;
  int line_number = 0, row = 0;
  while (!rest.empty()) {
    const std::size_t newline = rest.find('\n');
    const std::string_view line = rest.substr(0, newline);
    rest.remove_prefix(newline == std::string_view::npos ? rest.size() : newline + 1);
    ++line_number;
    if (trim(line).empty()) continue;
    const auto fields = split(line);
    if (!header) {
      bool matches = fields.size() == 7;
      for (std::size_t i = 0; matches && i < 7; ++i) matches = fields[i] == columns[i];
      if (!matches) {
        throw Error(path, "line " + std::to_string(line_number),
                    "expected the header px,py,pz,nx,ny,nz,mu");
      }
      header = true;
      continue;
    }
    ++row;
    const std::string where = "row " + std::to_string(row);
    if (fields.size() != 7) {
      throw Error(path, where,
                  "expected 7 comma-separated numbers, got " + std::to_string(fields.size()));
    }
    double v[7];
    for (std::size_t i = 0; i < 7; ++i) {
      const char* end = fields[i].data() + fields[i].size();
      const auto [ptr, ec] = std::from_chars(fields[i].data(), end, v[i]);
      if (ec != std::errc() || ptr != end || fields[i].empty() || !std::isfinite(v[i])) {
        throw Error(path, where,
                    std::string(columns[i]) + " '" + std::string(fields[i]) +
                        "' is not a finite number");
      }
    }
    Vec3 normal(v[3], v[4], v[5]);
    if (normal.cwiseAbs().maxCoeff() == 0.0) throw Error(path, where, "the normal is zero");
    // A normal whose squared length overflows or underflows is normalised from its largest
    // component instead; any other is normalised as written.
    const double squared = normal.squaredNorm();
    if (!std::isfinite(squared) || squared < std::numeric_limits<double>::min()) {
      normal /= normal.cwiseAbs().maxCoeff();
    }
    if (v[6] < 0.0) throw Error(path, where, "mu is negative");
    contacts.push_back(make_contact(Vec3(v[0], v[1], v[2]), normal, v[6]));
  }
  if (!header) throw Error(path, "", "empty file: expected the header px,py,pz,nx,ny,nz,mu");
  return contacts;
}

// The contact models take their edge count at compile time: pick the instantiation.
template <template <int> class Model, int Edges = min_edges>
std::vector<Wrench> wrenches_with_edges(int edges, const std::vector<Contact>& contacts,
                                        const WrenchFrame& frame) {
  if constexpr (Edges > max_edges) {
    return {};
  } else {
    if (edges == Edges) {
      return contact_wrenches(Model<Edges>{}, std::span<const Contact>(contacts), frame);
    }
    return wrenches_with_edges<Model, Edges + 1>(edges, contacts, frame);
  }
}

// The magnitude rule for contacts: every wrench component is finite and at most
// `largest_wrench_component` in magnitude, so epsilon and the 6-D volume stay finite. A contact
// whose torque |p - center| / radius, or whose friction, breaks it is refused by its row.
constexpr double largest_wrench_component = 1e30;

void check_wrench_magnitudes(const std::string& path, const std::vector<Contact>& contacts,
                             const std::vector<Wrench>& wrenches, const WrenchFrame& frame) {
  if (contacts.empty()) return;
  const std::size_t per_contact = wrenches.size() / contacts.size();
  for (std::size_t w = 0; w < wrenches.size(); ++w) {
    const double largest = wrenches[w].cwiseAbs().maxCoeff();
    if (largest <= largest_wrench_component) continue;  // false for NaN too
    const Contact& c = contacts[w / per_contact];
    char text[160];
    std::snprintf(text, sizeof text,
                  "its wrench reaches %.3g (|p - center| / radius = %.3g, mu = %.3g): beyond the "
                  "largest supported magnitude, %.0e",
                  largest, (c.point - frame.center).norm() / frame.torque_scale, c.mu,
                  largest_wrench_component);
    throw Error(path, "row " + std::to_string(w / per_contact + 1), text);
  }
}

}  // namespace

int run_quality(const Words& words) {
  const Arguments args(words, {"--contact", "--edges", "--center", "--radius"}, {});
  args.expect_positionals(1);
  const std::string path = args.positional(0, "CONTACTS.csv");
  const std::string model = args.value("--contact").value_or("point");
  if (model != "point" && model != "soft") throw UsageError("--contact must be point or soft");
  const double edges_value = args.number("--edges", 8.0);
  if (edges_value != std::floor(edges_value) || edges_value < min_edges ||
      edges_value > max_edges) {
    throw UsageError("--edges must be an integer from " + std::to_string(min_edges) + " to " +
                     std::to_string(max_edges));
  }
  const int edges = static_cast<int>(edges_value);
  const std::vector<double> center = args.numbers("--center", 3, {0.0, 0.0, 0.0});
  const double radius = args.number("--radius", 1.0);
  if (!(radius > 0.0)) throw UsageError("--radius must be positive");

  const std::vector<Contact> contacts = read_contacts(path);
  const WrenchFrame frame{Vec3(center[0], center[1], center[2]), radius};
  const std::vector<Wrench> wrenches =
      model == "point" ? wrenches_with_edges<PointWithFriction>(edges, contacts, frame)
                       : wrenches_with_edges<SoftFinger>(edges, contacts, frame);
  check_wrench_magnitudes(path, contacts, wrenches, frame);
  QualityScratch scratch;
  const GraspQuality q = grasp_quality(wrenches, scratch, VolumePolicy::always);

  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("contacts", contacts.size()).field("contact", model).field("edges", edges);
    json.field("epsilon", q.epsilon).field("volume", q.volume);
    json.field("form_closure", q.form_closure).field("wrenches", wrenches.size());
    json.field("status", status_name(q.status));
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("%s: %zu contacts, %s model, %d edges, %zu wrenches\n", path.c_str(),
                contacts.size(), model.c_str(), edges, wrenches.size());
    std::printf("  epsilon       %.9g\n", q.epsilon);
    std::printf("  volume        %.9g\n", q.volume);
    std::printf("  form closure  %s (%.*s)\n", q.form_closure ? "yes" : "no",
                static_cast<int>(status_name(q.status).size()), status_name(q.status).data());
  }
  return 0;
}

}  // namespace graspdb::cli
