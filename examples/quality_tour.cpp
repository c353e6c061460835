// Grasp quality of six point contacts with friction at the face centres of a cube: wrenches
// through the contact model, then form closure, Ferrari-Canny epsilon and GWS volume.

#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <vector>

#include <graspdb/contact/point_with_friction.hpp>
#include <graspdb/contact/wrenches.hpp>
#include <graspdb/quality/closure.hpp>
#include <graspdb/quality/grasp_quality.hpp>

int main() {
  using graspdb::Vec3;
  const double mu = 0.5;
  std::vector<graspdb::Contact> contacts;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {1.0, -1.0}) {
      Vec3 p = Vec3::Zero();
      p[axis] = side;                                      // face centre of the cube [-1, 1]^3
      contacts.push_back(graspdb::make_contact(p, -p, mu));  // inward normal
    }
  }
  // Torques about the centre, divided by the object's max radius (GraspIt!'s torque scale).
  const graspdb::WrenchFrame frame{Vec3::Zero(), std::sqrt(3.0)};
  const std::vector<graspdb::Wrench> wrenches =
      graspdb::contact_wrenches(graspdb::PointWithFriction<8>{}, contacts, frame);

  graspdb::QualityScratch scratch;  // reuse across grasps: the fast paths then never allocate
  const bool closure = graspdb::is_form_closure(wrenches, scratch);
  const graspdb::GraspQuality q =
      graspdb::grasp_quality(wrenches, scratch, graspdb::VolumePolicy::always);
  const std::string_view status = graspdb::status_name(q.status);
  std::printf("%zu wrenches, form closure %s, epsilon %.6f, volume %.6g (%.*s)\n",
              wrenches.size(), closure ? "yes" : "no", q.epsilon, q.volume,
              static_cast<int>(status.size()), status.data());
  return closure && q.epsilon > 0.0 ? 0 : 1;
}
