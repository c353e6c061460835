// Load a mesh, prepare it as an Object, read its mass properties, write a procedural mesh.
// Usage: example_mesh_tour [MESH] (default: the bundled Stanford bunny).

#include <cstdio>
#include <filesystem>
#include <utility>

#include <graspdb/geometry/io/load_mesh.hpp>
#include <graspdb/geometry/io/ply.hpp>
#include <graspdb/geometry/object.hpp>
#include <graspdb/geometry/principal_axes.hpp>
#include <graspdb/geometry/primitives.hpp>

int main(int argc, char** argv) try {
  const std::filesystem::path path =
      argc > 1 ? argv[1] : std::filesystem::path(GRASPDB_EXAMPLES_DATA_DIR) / "bunny.off";
  graspdb::TriMesh mesh = graspdb::load_mesh(path);        // OFF, OBJ, STL or PLY
  const graspdb::Object object(std::move(mesh), path.string());
  const graspdb::MassProperties& p = object.properties();
  std::printf("%s: volume %.6g, centre of mass (%.4g, %.4g, %.4g), approximate radius %.4g, "
              "max radius %.4g, %s\n",
              object.name().c_str(), p.volume, p.center_of_mass.x(), p.center_of_mass.y(),
              p.center_of_mass.z(), p.approximate_radius, p.max_radius,
              p.watertight ? "watertight" : "open");

  const graspdb::PrincipalFrame frame = graspdb::principal_axes(object.mesh());
  std::printf("surface variances along the principal axes: %.4g %.4g %.4g\n",
              frame.variances.x(), frame.variances.y(), frame.variances.z());

  const auto torus_path = std::filesystem::temp_directory_path() / "graspdb_torus.ply";
  graspdb::write_ply(graspdb::make_torus(0.05, 0.01, 64, 32), torus_path,
                     graspdb::PlyEncoding::binary_little_endian);
  std::printf("wrote %s (%zu triangles)\n", torus_path.c_str(),
              graspdb::load_mesh(torus_path).triangles.size());
  return 0;
} catch (const graspdb::Error& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
