#pragma once
/// \file
/// The `HandModel` concept: what a hand policy provides. A hand is one struct of static
/// tables and functions, so a user's own hand is one header and needs to inherit nothing:
///
/// - sizes: `dof`, `eigengrasp_dim`, `joint_count`, `link_count`, `chain_count`
///   (`static constexpr int`), and `name` (a `std::string_view`, the registry's runtime name);
/// - `dofs`: `std::array<DofSpec, dof>`, `joints`: `std::array<JointSpec, joint_count>`,
///   `chains`: `std::array<ChainSpec, chain_count>` (constexpr tables, spec.hpp);
/// - `links()`: a `std::vector<LinkSpec>` of `link_count` links, the palm first, each link
///   after the links it is carried by (built once, when `Hand<H>` is made);
/// - `eigengrasp_basis()`: `Eigen::Matrix<double, dof, eigengrasp_dim>` with the eigengrasps
///   as unit columns, `eigengrasp_origin()`: `Eigen::Matrix<double, dof, 1>`;
/// - `approach_frame()`: the approach frame in the palm frame, its z axis the direction in
///   which the hand approaches an object;
/// - `contact_model`: the `ContactModel` (contact/concepts.hpp) of the contacts on its links,
///   edge count included (the shipped hands: GraspIt!'s `PointWithFriction<8>`), and, when
///   some link's `LinkSpec::contact` is `LinkContact::soft`, `soft_contact_model` for those
///   links' contacts (`SoftFinger<8>`); both are default-constructed to make wrenches;
/// - optionally `fingertips()`: per chain, the fingertip point in its tip link's frame;
/// - optionally `chain_gap_tolerance` (`static constexpr double`, m): how far a link's shapes
///   may stand off the link before it in its chain (hands generated from URDFs whose collision
///   bodies leave gaps); the hand battery checks contiguity within it, else within 0.1 mm;
/// - optionally `eigengrasp_amplitude_ranges()`: `std::array<AmplitudeRange, eigengrasp_dim>`,
///   the amplitudes the planner searches each eigengrasp over (GraspIt!'s `<Limits>`); without
///   it, each eigengrasp's reach over the DOF limits (eigengrasp_reach.hpp).
///
/// `Hand<H>` (hand.hpp) checks the tables' consistency when it is built.

#include <array>
#include <concepts>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "graspdb/contact/concepts.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/hand/spec.hpp"

namespace graspdb {

/// Whether hand policy H names the amplitude ranges of its eigengrasps.
template <class H>
concept HasEigengraspAmplitudeRanges = requires { H::eigengrasp_amplitude_ranges(); };

/// Whether hand policy H names a model for its soft links' contacts.
template <class H>
concept HasSoftContactModel = requires { typename H::soft_contact_model; };

template <class H>
concept HandModel = requires {
  { H::name } -> std::convertible_to<std::string_view>;
  requires H::dof > 0;
  requires H::eigengrasp_dim > 0 && H::eigengrasp_dim <= H::dof;
  requires H::joint_count >= H::dof;
  requires H::link_count >= 2;
  requires H::chain_count >= 1;
  { H::dofs } -> std::convertible_to<std::array<DofSpec, H::dof>>;
  { H::joints } -> std::convertible_to<std::array<JointSpec, H::joint_count>>;
  { H::chains } -> std::convertible_to<std::array<ChainSpec, H::chain_count>>;
  { H::links() } -> std::convertible_to<std::vector<LinkSpec>>;
  { H::eigengrasp_basis() } -> std::convertible_to<Eigen::Matrix<double, H::dof, H::eigengrasp_dim>>;
  { H::eigengrasp_origin() } -> std::convertible_to<Eigen::Matrix<double, H::dof, 1>>;
  { H::approach_frame() } -> std::convertible_to<Pose>;
  typename H::contact_model;
  requires ContactModel<typename H::contact_model>;
} && (!HasSoftContactModel<H> || ContactModel<typename H::soft_contact_model>) &&
    (!HasEigengraspAmplitudeRanges<H> || requires {
      { H::eigengrasp_amplitude_ranges() } -> std::convertible_to<std::array<AmplitudeRange, H::eigengrasp_dim>>;
    });

}  // namespace graspdb
