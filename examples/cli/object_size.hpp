#pragma once
// Whether a mesh has a size the hand can hold, checked by every subcommand that grasps a mesh
// (`graspdb grasp`, `eigengrasp`, `plan`) before it plans. Meshes are read in metres, and many
// are not in metres (the bundled bunny's max radius is 7.97): a planner given a bunny eight
// metres across searches for its whole time limit and finds nothing, so the CLI says at once
// which --scale would fit instead.
//
// What a hand can hold is measured on the hand model itself, by its maximum aperture A: the
// largest distance between two of its fingertips, or a fingertip and the approach frame's
// origin (the palm), with every closing DOF at its open limit and the others at the
// eigengrasp origin (33 cm for the Barrett hand, 25 cm for the human hand). An object whose
// approximate radius exceeds A is twice as wide as the open hand, so no finger closes around
// it; one below A / 40 (8 mm for the Barrett hand) is far smaller than the fingers that would
// have to pinch it. Both are far outside what the hand can hold and refused, unless the user
// asks to go on (`--any-size`), which turns the refusal into a warning.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/hand.hpp"

namespace graspdb::cli {

/// The approximate radii (m) of the objects a hand can hold: from `min_radius` to
/// `max_radius`.
struct HoldableSize {
  double min_radius = 0.0;
  double max_radius = 0.0;
};

/// The hand's maximum aperture (m): see the file comment.
template <HandModel H>
double maximum_aperture(const Hand<H>& hand) {
  typename Hand<H>::Dofs open = hand.eigengrasp_origin();
  for (int d = 0; d < Hand<H>::dof; ++d) {
    if (hand.velocity()[d] > 0.0) open[d] = hand.lower()[d];
    if (hand.velocity()[d] < 0.0) open[d] = hand.upper()[d];
  }
  typename Hand<H>::LinkPoses poses;
  hand.forward_kinematics(hand.joint_values(open), poses);
  std::vector<Vec3> points{hand.approach_frame().translation()};
  for (int c = 0; c < Hand<H>::chain_count; ++c) {
    points.push_back(poses[static_cast<std::size_t>(hand.chain_tip(c))] * hand.fingertip(c));
  }
  double aperture = 0.0;
  for (const Vec3& a : points) {
    for (const Vec3& b : points) aperture = std::max(aperture, (a - b).norm());
  }
  return aperture;
}

/// The sizes hand `hand` can hold: approximate radii from its maximum aperture / 40 to its
/// maximum aperture.
template <HandModel H>
HoldableSize holdable_size(const Hand<H>& hand) {
  const double aperture = maximum_aperture(hand);
  return {aperture / 40.0, aperture};
}

/// The scale that brings a mesh whose approximate radius is `radius` at scale `scale` to the
/// middle of `size` (the geometric mean of its ends), rounded to two significant digits.
inline double fitting_scale(double radius, double scale, const HoldableSize& size) {
  const double exact = scale * std::sqrt(size.min_radius * size.max_radius) / radius;
  const double unit = std::pow(10.0, std::floor(std::log10(exact)) - 1.0);
  return std::round(exact / unit) * unit;
}

/// The `--any-size` switch of the grasping subcommands.
inline constexpr const char* any_size_flag = "--any-size";

/// Refuses `object` (read from `mesh`, scaled by `scale`) with an `Error` when its
/// approximate radius lies outside what `hand` can hold, naming its size, the hand's range
/// and the --scale that would fit; with `go_on` (`--any-size`), prints that on stderr as a
/// warning instead and returns.
template <HandModel H>
void check_object_size(const Hand<H>& hand, const Object& object, const std::string& mesh,
                       double scale, bool go_on) {
  const HoldableSize size = holdable_size(hand);
  const double radius = object.approximate_radius();
  if (radius >= size.min_radius && radius <= size.max_radius) return;
  char reason[512];
  std::snprintf(reason, sizeof reason,
                "approximate radius %.3g (max radius %.3g) at --scale %g is far outside what %.*s "
                "can hold (an approximate radius of %.3g to %.3g m; meshes are read in metres): "
                "try --scale %g",
                radius, object.max_radius(), scale, static_cast<int>(hand.name().size()),
                hand.name().data(), size.min_radius, size.max_radius,
                fitting_scale(radius, scale, size));
  if (!go_on) throw Error(mesh, "size", std::string(reason) + ", or " + any_size_flag + " to go on");
  std::fprintf(stderr, "warning: %s: size: %s\n", mesh.c_str(), reason);
}

}  // namespace graspdb::cli
