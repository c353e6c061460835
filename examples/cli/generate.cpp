// graspdb generate --out DIR [--count N] [--seed N] [--json]: writes the procedural labelled
// object set as a models directory (`write_object_set`): DIR/m<id>.off per model at graspable
// size (scale 1.0, metres, centre of mass at the origin), DIR/generated.cla (PSB class file)
// and DIR/models.csv (family, label, rescale factor and approximate radius at each scale).

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "graspdb/dataset/label.hpp"
#include "graspdb/dataset/model_directory.hpp"
#include "graspdb/dataset/object_set.hpp"

namespace graspdb::cli {

int run_generate(const Words& words) {
  const Arguments args(words, {"--out", "--count", "--seed"}, {});
  args.expect_positionals(0);
  const auto out_text = args.value("--out");
  if (!out_text) throw UsageError("missing --out DIR");
  const std::filesystem::path out = *out_text;
  const auto count = args.integer<std::uint64_t>("--count", 68, 1, 1000000);
  const auto seed = args.integer<std::uint64_t>("--seed", 1, 0, std::numeric_limits<std::int64_t>::max());

  std::vector<std::uint32_t> ids(count);
  for (std::uint64_t id = 0; id < count; ++id) ids[id] = static_cast<std::uint32_t>(id);
  const bool progress = isatty(fileno(stderr)) != 0;
  const std::vector<ObjectModel> models =
      write_object_set(out, ids, seed, [progress](std::size_t written, std::size_t total) {
        if (progress) std::fprintf(stderr, "\rgenerating %zu/%zu", written, total);
      });
  if (progress) std::fprintf(stderr, "\n");
  const std::filesystem::path cla = out / object_set_cla_file;
  const std::filesystem::path csv = out / object_set_manifest_file;
  std::map<std::string, std::size_t> per_class;
  for (const ObjectModel& m : models) ++per_class[format_label(m.label)];
  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("out", out.string()).field("seed", static_cast<std::int64_t>(seed));
    json.field("count", models.size()).field("classification", cla.string());
    json.field("manifest", csv.string());
    json.key("classes").begin_object();
    for (const auto& [path, n] : per_class) json.field(path, n);
    json.end_object();
    json.key("models").begin_array();
    for (const ObjectModel& m : models) {
      json.begin_object();
      json.field("id", static_cast<std::int64_t>(m.id)).field("file", model_file_name(m.id));
      json.field("category", m.family).field("class", format_label(m.label));
      json.field("rescale", m.rescale).field("approximate_radius", m.approximate_radius);
      json.end_object();
    }
    json.end_array();
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("wrote %zu models (seed %llu) to %s\n", models.size(),
                static_cast<unsigned long long>(seed), out.string().c_str());
    std::printf("  %-22s %s\n", "class", "models");
    for (const auto& [path, n] : per_class) std::printf("  %-22s %zu\n", path.c_str(), n);
    std::printf("class file %s, manifest %s\n", cla.string().c_str(), csv.string().c_str());
  }
  return 0;
}

}  // namespace graspdb::cli
