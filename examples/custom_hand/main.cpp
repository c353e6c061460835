// A hand of your own: the three-finger gripper of three_finger_gripper.hpp grasps a box, a
// lying cylinder and a ball from above. Hand<ThreeFingerGripper<>> turns the policy's
// tables into the model every hand algorithm runs on; then, for each object: preshape from
// eigengrasp amplitudes and develop the grasp (approach until contact, autograsp, the grasp's
// epsilon, volume and form closure). Exits 0 only when every grasp reaches form closure with
// no link inside its object.

#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <string_view>
#include <vector>

#include <graspdb/geometry/object.hpp>
#include <graspdb/geometry/primitives.hpp>
#include <graspdb/geometry/transform.hpp>
#include <graspdb/hand/collision.hpp>
#include <graspdb/hand/develop_grasp.hpp>
#include <graspdb/hand/eigengrasp.hpp>
#include <graspdb/quality/status.hpp>

#include "three_finger_gripper.hpp"

namespace {

using Gripper = custom_hand::ThreeFingerGripper<graspdb::Rubber>;
constexpr double deg = std::numbers::pi / 180.0;

void print(std::string_view text) {
  std::printf("%.*s", static_cast<int>(text.size()), text.data());
}

// Grasps `object` from 0.2 m above its centre, the palm facing down (-z) and the thumb toward
// +y, preshaped by eigengrasp amplitudes `preshape`. True on form closure with no link
// interpenetrating the object.
bool grasp_from_above(const graspdb::Hand<Gripper>& hand, const graspdb::Object& object,
                      const Eigen::Vector2d& preshape, graspdb::HandScratch<Gripper>& scratch) {
  const double height = 0.2;
  graspdb::Pose pose = graspdb::Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(std::numbers::pi, graspdb::Vec3::UnitX()).toRotationMatrix();
  pose.translation() = object.center() + graspdb::Vec3(0.0, 0.0, height);
  const auto start =
      graspdb::HandState<Gripper>::at(hand, pose, graspdb::eigengrasp_to_dofs(hand, preshape));
  print(object.name());
  if (graspdb::in_collision(hand, start, object, scratch)) {
    std::printf(": the start pose collides\n");
    return false;
  }
  // Approach until contact, autograsp, rate the contacts: the volume only for form closure.
  graspdb::DevelopOptions options;
  options.approach_distance = height;
  options.close_at = graspdb::CloseAt::contact_else_stop;
  options.volume = graspdb::VolumePolicy::if_form_closure;
  const graspdb::DevelopedGrasp<Gripper> grasp = graspdb::develop_grasp(hand, start, object, scratch, options);
  if (grasp.status == graspdb::DevelopStatus::approach_missed) {
    std::printf(": the approach missed the object\n");
    return false;
  }
  const std::vector<graspdb::Contact>& contacts = grasp.contacts;
  const graspdb::GraspQuality& q = grasp.quality;
  const bool penetrates = graspdb::in_collision(hand, grasp.closed, object, scratch);

  std::printf(": dofs");
  for (int d = 0; d < Gripper::dof; ++d) std::printf(" %.1f", grasp.closed.dofs[d] / deg);
  std::printf(" deg; epsilon %.3f, volume %.3g, form closure %s, interpenetration %s\n",
              q.epsilon, q.volume, q.form_closure ? "yes" : "no", penetrates ? "yes" : "no");
  std::printf("  %zu contacts:", contacts.size());
  for (int k = 0; k < Gripper::link_count; ++k) {
    int n = 0;
    for (const graspdb::Contact& c : contacts) n += c.link == k ? 1 : 0;
    if (n == 0) continue;
    std::printf(" ");
    print(hand.link(k).name);
    std::printf(" %d", n);
  }
  std::printf("\n");
  return q.form_closure && !penetrates;
}

}  // namespace

int main() {
  try {
    const graspdb::Hand<Gripper> hand;      // checks the policy's tables; throws on a bad one
    graspdb::HandScratch<Gripper> scratch;  // reused by every call below
    print(hand.name());
    std::printf(": %d DOFs (", Gripper::dof);
    for (int d = 0; d < Gripper::dof; ++d) {
      if (d > 0) std::printf(", ");
      print(hand.dof_spec(d).name);
      std::printf(" %.0f..%.0f deg", hand.lower()[d] / deg, hand.upper()[d] / deg);
    }
    std::printf("), %d links, %d eigengrasps\n", Gripper::link_count, Gripper::eigengrasp_dim);

    // Preshapes as eigengrasp amplitudes (EG0 scissor, EG1 close) about the origin, which is
    // scissored 20 deg and half closed; EG1 = -2 opens the fingers fully. Parallel fingers
    // for the box (a fingertip grasp) and the lying cylinder (the fingers wrap around it);
    // for the ball B and C scissored until their closing planes pass through its centre.
    using D = Gripper::dimensions;
    const double s0 = hand.eigengrasp_origin()[Gripper::scissor];
    const double aim = std::atan2(D::finger_x, D::finger_y);
    graspdb::Pose lay = graspdb::Pose::Identity();
    lay.linear() = Eigen::AngleAxisd(90.0 * deg, graspdb::Vec3::UnitY()).toRotationMatrix();
    const graspdb::Object box(graspdb::make_box(graspdb::Vec3(0.08, 0.05, 0.12)), "box");
    const graspdb::Object lying(
        graspdb::transformed(graspdb::make_cylinder(0.035, 0.12, 48), lay), "lying cylinder");
    const graspdb::Object ball(graspdb::make_icosphere(0.04, 3), "ball");
    bool ok = grasp_from_above(hand, box, {-s0, -2.0}, scratch);
    ok = grasp_from_above(hand, lying, {-s0, -2.0}, scratch) && ok;
    ok = grasp_from_above(hand, ball, {aim - s0, -2.0}, scratch) && ok;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom_hand: %s\n", e.what());
    return 1;
  }
}
