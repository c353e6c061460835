// graspdb massprops MESH [--scale S] [--json]: the mass properties the database stores for a
// model (README.md, "The graspdb CLI").

#include <cstdio>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "mesh_report.hpp"
#include "scaled_mesh.hpp"
#include "graspdb/geometry/mass_properties.hpp"

namespace graspdb::cli {

int run_massprops(const Words& words) {
  const Arguments args(words, {"--scale"}, {});
  args.expect_positionals(1);
  const std::string path = args.positional(0, "MESH");
  const double scale = args.number("--scale", 1.0);
  if (!(scale > 0.0)) throw UsageError("--scale must be positive");

  const TriMesh mesh = load_scaled_mesh(path, scale);
  const MassProperties props = mass_properties_of(mesh, path, scale);

  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("mesh", path).field("scale", scale);
    write_mass_properties(json, mesh, props);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("%s (scale %g)\n", path.c_str(), scale);
    print_mass_properties(mesh, props);
  }
  return 0;
}

}  // namespace graspdb::cli
