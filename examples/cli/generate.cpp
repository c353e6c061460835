// graspdb generate --out DIR [--count N] [--seed N] [--json]: writes the procedural labelled
// object set (DESIGN.md section 5): DIR/m<id>.off per model at graspable size (scale 1.0,
// metres, centre of mass at the origin), DIR/generated.cla (PSB class file) and
// DIR/models.csv (category, class, rescale factor and approximate radius at each scale).

#include <unistd.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/database/cla.hpp"
#include "graspdb/database/graspable_size.hpp"
#include "graspdb/database/object_set.hpp"
#include "graspdb/geometry/io/detail/file_bytes.hpp"
#include "graspdb/geometry/io/off.hpp"

namespace graspdb::cli {

namespace {

std::string number(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

}  // namespace

int run_generate(const Words& words) {
  const Arguments args(words, {"--out", "--count", "--seed"}, {});
  args.expect_positionals(0);
  const auto out_text = args.value("--out");
  if (!out_text) throw UsageError("missing --out DIR");
  const std::filesystem::path out = *out_text;
  const auto count = args.integer<std::uint64_t>("--count", 68, 1, 1000000);
  const auto seed = args.integer<std::uint64_t>("--seed", 1, 0, std::numeric_limits<std::int64_t>::max());

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (!std::filesystem::is_directory(out)) {
    throw Error(out.string(), "", ec ? "cannot create the directory: " + ec.message()
                                     : "exists and is not a directory");
  }
  const bool progress = isatty(fileno(stderr)) != 0;
  std::vector<ObjectModel> models;
  models.reserve(count);
  std::string manifest =
      "id,file,category,class,rescale,approximate_radius,radius_0.75,radius_1,radius_1.25,"
      "radius_1.5,vertices,triangles\n";
  for (std::uint64_t id = 0; id < count; ++id) {
    ObjectModel model = generate_model(static_cast<std::uint32_t>(id), seed);
    write_off(model.mesh, out / model_file_name(model.id));
    manifest += std::to_string(model.id) + ',' + model_file_name(model.id) + ',' + model.category +
                ',' + model.class_path + ',' + number(model.rescale) + ',' +
                number(model.approximate_radius);
    for (double scale : database_scales) manifest += ',' + number(scale * model.approximate_radius);
    manifest += ',' + std::to_string(model.mesh.vertices.size()) + ',' +
                std::to_string(model.mesh.triangles.size()) + '\n';
    model.mesh = TriMesh{};  // written: keep only the record
    models.push_back(std::move(model));
    if (progress) std::fprintf(stderr, "\rgenerating %llu/%llu", static_cast<unsigned long long>(id + 1),
                               static_cast<unsigned long long>(count));
  }
  if (progress) std::fprintf(stderr, "\n");
  const std::filesystem::path cla = out / "generated.cla";
  const std::filesystem::path csv = out / "models.csv";
  write_cla(object_set_classification(models), cla);
  detail::write_file_bytes(csv, manifest);

  std::map<std::string, std::size_t> per_class;
  for (const ObjectModel& m : models) ++per_class[m.class_path];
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
      json.field("category", m.category).field("class", m.class_path);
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
