#pragma once
// A `Grasp` record as the shared JSON grasp shape (README.md, "The graspdb CLI"): the
// pre-grasp (pose, `dofs`, `eigen`), the grasp (pose, `dofs`, `joint_values`), contacts,
// epsilon, volume. The caller adds its own fields to the object before closing it.

#include "hand_report.hpp"
#include "json.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb::cli {

/// Opens an object and writes the grasp's fields into it (the caller closes it).
template <HandModel H>
void begin_grasp_json(JsonWriter& json, const Hand<H>& hand, const Grasp& g) {
  json.begin_object();
  json.key("pregrasp").begin_object();
  write_pose(json, g.pregrasp_pose);
  write_pregrasp_posture(json, g.pregrasp_dofs, g.pregrasp_eigen);
  json.end_object();
  json.key("grasp").begin_object();
  write_pose(json, g.grasp_pose);
  write_grasp_posture(json, g.grasp_dofs, g.grasp_joints);
  json.end_object();
  write_contacts(json, hand, g.contacts);
  json.field("epsilon", g.epsilon).field("volume", g.volume);
}

}  // namespace graspdb::cli
