// graspdb hand H [--eigen a1,a2] [--json]: the DOFs, joint values, link poses (palm frame)
// and fingertip positions of hand H at an eigengrasp amplitude vector (default: the origin).

#include <cstdio>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "hand_report.hpp"
#include "json.hpp"
#include "graspdb/hand/eigengrasp.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb::cli {

int run_hand(const Words& words) {
  const Arguments args(words, {"--eigen"}, {});
  args.expect_positionals(1);
  const std::string name = args.positional(0, "H (a hand name)");
  return with_hand(name, [&](const auto& hand) {
    using H = typename std::decay_t<decltype(hand)>::Policy;
    const auto a = parse_eigen<H>(args);
    const auto dofs = eigengrasp_to_dofs(hand, a);
    const auto joints = hand.joint_values(dofs);
    typename Hand<H>::LinkPoses poses;
    hand.forward_kinematics(joints, poses);
    if (args.json()) {
      JsonWriter json;
      json.begin_object();
      json.field("hand", hand.name()).field("dof", Hand<H>::dof);
      json.field("eigen", a).field("dofs", dofs).field("joints", joints);  // joints: alias
      json.field("joint_values", joints);
      json.key("links").begin_array();
      for (int k = 0; k < Hand<H>::link_count; ++k) {
        json.begin_object();
        json.field("name", hand.link(k).name);
        write_pose(json, poses[static_cast<std::size_t>(k)]);
        json.end_object();
      }
      json.end_array();
      json.key("fingertips").begin_array();
      for (int c = 0; c < Hand<H>::chain_count; ++c) {
        json.value(Vec3(poses[static_cast<std::size_t>(hand.chain_tip(c))] * hand.fingertip(c)));
      }
      json.end_array();
      json.key("approach_frame").begin_object();
      write_pose(json, hand.approach_frame());
      json.end_object();
      json.end_object();
      std::printf("%s\n", json.str().c_str());
      return 0;
    }
    std::printf("%.*s: %d DOFs, %d links, %d chains (palm frame, metres, radians)\n",
                static_cast<int>(hand.name().size()), hand.name().data(), Hand<H>::dof,
                Hand<H>::link_count, Hand<H>::chain_count);
    print_vector("eigen", a);
    print_vector("dofs", dofs);
    for (int k = 0; k < Hand<H>::link_count; ++k) {
      const Vec3 p = poses[static_cast<std::size_t>(k)].translation();
      std::printf("  link %-14.*s %9.5f %9.5f %9.5f\n", static_cast<int>(hand.link(k).name.size()),
                  hand.link(k).name.data(), p.x(), p.y(), p.z());
    }
    for (int c = 0; c < Hand<H>::chain_count; ++c) {
      const Vec3 tip = poses[static_cast<std::size_t>(hand.chain_tip(c))] * hand.fingertip(c);
      std::printf("  fingertip %d          %9.5f %9.5f %9.5f\n", c, tip.x(), tip.y(), tip.z());
    }
    return 0;
  });
}

}  // namespace graspdb::cli
