// graspdb grasp MESH --hand H --pose x,y,z,qw,qx,qy,qz [--eigen a1,a2] [--approach D]
// [--scale S] [--any-size] [--json]: scale the mesh by S about its centre of mass (default 1),
// refuse it when it is far outside what the hand can hold (object_size.hpp; --any-size warns
// and goes on), place hand H's approach frame at the pose (object frame, metres, w x y z
// quaternion) with the posture of the eigengrasp amplitudes, approach up to D metres (default
// 0.5) until contact, autograsp, and print the final DOFs, the contacts, epsilon, volume and
// closure.

#include <cstdio>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "hand_report.hpp"
#include "json.hpp"
#include "object_size.hpp"
#include "scaled_mesh.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/develop_grasp.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb::cli {

int run_grasp(const Words& words) {
  const Arguments args(words, {"--hand", "--pose", "--eigen", "--approach", "--scale"},
                       {any_size_flag});
  args.expect_positionals(1);
  const std::string path = args.positional(0, "MESH");
  const auto hand_name = args.value("--hand");
  if (!hand_name) throw UsageError("missing --hand H");
  const Pose pose = parse_pose(args, "--pose");
  const double approach = args.number("--approach", 0.5);
  if (!(approach >= 0.0)) throw UsageError("--approach must be non-negative");
  const double scale = args.number("--scale", 1.0);
  if (!(scale > 0.0)) throw UsageError("--scale must be positive");
  const Object object(load_scaled_mesh(path, scale), path);
  return with_hand(*hand_name, [&](const auto& hand) {
    check_object_size(hand, object, path, scale, args.has(any_size_flag));
    using H = typename std::decay_t<decltype(hand)>::Policy;
    const auto a = parse_eigen<H>(args);
    HandScratch<H> scratch;
    const auto start = HandState<H>::at(hand, pose, eigengrasp_to_dofs(hand, a));
    DevelopOptions options;
    options.approach_distance = approach;
    const DevelopedGrasp<H> grasp = develop_grasp(hand, start, object, scratch, options);
    if (grasp.status == DevelopStatus::start_in_collision) {
      throw Error(path, "--pose", "the hand interpenetrates the object at the given pose");
    }
    const std::vector<Contact>& contacts = grasp.contacts;
    const GraspQuality& q = grasp.quality;
    const bool clear = !in_collision(hand, grasp.closed, object, scratch);
    if (args.json()) {
      JsonWriter json;
      json.begin_object();
      json.field("hand", hand.name()).field("mesh", object.name());
      json.key("pregrasp").begin_object();
      write_pose(json, grasp.approached.pose);
      write_pregrasp_posture(json, grasp.approached.dofs, a);
      json.end_object();
      json.key("grasp").begin_object();
      write_pose(json, grasp.closed.pose);
      json.field("joints", grasp.closed.dofs);  // the DOF values' old name (dropped in 1.0)
      json.field("dofs", grasp.closed.dofs).field("joint_values", grasp.closed.joints);
      json.end_object();
      write_contacts(json, hand, contacts);
      json.field("epsilon", q.epsilon).field("volume", q.volume);
      json.field("form_closure", q.form_closure).field("status", status_name(q.status));
      json.field("approach_distance", grasp.approach_distance).field("approach_contact", grasp.approach_contact);
      json.field("collision_free", clear).field("scale", scale);
      json.end_object();
      std::printf("%s\n", json.str().c_str());
      return 0;
    }
    std::printf("%s with %.*s: approached %.4f m (%s)\n", object.name().c_str(),
                static_cast<int>(hand.name().size()), hand.name().data(), grasp.approach_distance,
                grasp.approach_contact ? "contact" : "no contact");
    print_vector("dofs", grasp.closed.dofs);
    std::printf("  %zu contacts\n", contacts.size());
    for (const Contact& c : contacts) {
      std::printf("    %-14.*s point %9.5f %9.5f %9.5f  normal %7.4f %7.4f %7.4f  mu %.2f\n",
                  static_cast<int>(hand.link(c.link).name.size()), hand.link(c.link).name.data(),
                  c.point.x(), c.point.y(), c.point.z(), c.normal.x(), c.normal.y(), c.normal.z(), c.mu);
    }
    std::printf("  epsilon       %.6g\n  volume        %.6g\n  form closure  %s\n", q.epsilon,
                q.volume, q.form_closure ? "yes" : "no");
    return 0;
  });
}

}  // namespace graspdb::cli
