// A program outside the graspdb tree, built against the installed package: it includes the
// umbrella header, prepares a procedural object and checks analytic answers, so a broken
// install, a missing dependency or a header that does not stand alone fails here.
#include <graspdb/graspdb.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const graspdb::Object box(graspdb::make_box(graspdb::Vec3(0.2, 0.2, 0.2)), "box");
  // Unit-density cube of edge 0.2 m: volume 0.008 m^3.
  const bool volume_ok = std::abs(box.properties().volume - 0.008) < 1e-12;
  // A ray from (0, 0, 1) straight down first meets the top face at z = 0.1: distance 0.9.
  const auto hit = graspdb::ray_cast(box.tree(), graspdb::Vec3(0, 0, 1), graspdb::Vec3(0, 0, -1));
  const bool ray_ok = hit && std::abs(hit->distance - 0.9) < 1e-12;
  std::printf("downstream: volume %.6g, ray distance %.6g\n", box.properties().volume,
              hit ? hit->distance : -1.0);
  return volume_ok && ray_ok ? 0 : 1;
}
