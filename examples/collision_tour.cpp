// Collision queries of a box-shaped finger link against a mesh object: intersection, contacts
// within 0.1 mm, and an approach along a line until first contact.
// Usage: example_collision_tour [MESH] (default: the bundled sphere of radius 0.5).

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <graspdb/collision/advance.hpp>
#include <graspdb/collision/contacts.hpp>
#include <graspdb/collision/distance.hpp>
#include <graspdb/collision/intersect.hpp>
#include <graspdb/geometry/object.hpp>

int main(int argc, char** argv) try {
  const std::filesystem::path path =
      argc > 1 ? argv[1] : std::filesystem::path(GRASPDB_EXAMPLES_DATA_DIR) / "sphere.off";
  const graspdb::Object object = graspdb::load_object(path);

  const graspdb::Box link(graspdb::Vec3(0.035, 0.0135, 0.0095));  // half extents (m)
  graspdb::Pose pose = graspdb::Pose::Identity();
  pose.translation() = object.center() + graspdb::Vec3(0, 0, 1.5 * object.max_radius());

  const bool hit = graspdb::intersects(object.tree(), link, pose);  // libccd GJK
  std::printf("link at %.3g m above the centre intersects: %s\n", 1.5 * object.max_radius(),
              hit ? "yes" : "no");

  // Approach straight down, by up to twice the object's max radius, until first contact (to
  // 0.1 mm) by conservative advancement: the link is the one item, its points moving 1 m per
  // metre s of travel, and its gap to the mesh is the exact distance.
  const graspdb::Vec3 start = pose.translation(), down(0, 0, -1);
  const auto place = [&](double s) { pose.translation() = start + s * down; };
  const auto gap = [&](std::size_t, double cap) {
    return graspdb::shape_distance_lower_bound(object.tree(), link, pose, cap, 1.0);
  };
  const double speed[] = {1.0};
  graspdb::AdvanceScratch scratch;  // reused across calls: no allocation per query
  const graspdb::AdvanceResult m =
      graspdb::advance_to_contact(speed, 2.0 * object.max_radius(), 1e-4, place, gap, scratch);
  std::printf("approach stopped after %.6f m (contact: %s)\n", m.s, m.contact() ? "yes" : "no");

  std::vector<graspdb::MeshContact> contacts;  // reused across calls: no allocation per query
  graspdb::find_contacts(object.tree(), link, pose, 1e-4, contacts);
  for (const graspdb::MeshContact& c : contacts) {
    std::printf("  contact on triangle %u at (%.4f, %.4f, %.4f), inward normal (%.3f, %.3f, "
                "%.3f), gap %.2e m\n",
                c.triangle, c.object_point.x(), c.object_point.y(), c.object_point.z(),
                c.normal.x(), c.normal.y(), c.normal.z(), c.distance);
  }
  return contacts.empty() ? 1 : 0;
} catch (const graspdb::Error& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
