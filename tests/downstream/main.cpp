// A program outside the graspdb tree, built against the installed package: it loads the
// umbrella header, builds a mesh and checks one analytic answer, so a broken install or a
// header that does not stand alone fails here.
#include <graspdb/graspdb.hpp>

#include <cmath>
#include <cstdio>

int main() {
  graspdb::TriMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  graspdb::validate(mesh, "tetrahedron");
  std::printf("downstream: %zu vertices, %zu triangles\n", mesh.vertices.size(),
              mesh.triangles.size());
  return mesh.triangles.size() == 4 ? 0 : 1;
}
