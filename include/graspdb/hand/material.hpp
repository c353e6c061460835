#pragma once
/// \file
/// Materials of a hand's contact surfaces, as policies: the friction coefficient against the
/// object (the CGDB's objects are one material) and whether the surface is soft. The values
/// are the paper's: metal Barrett fingers mu = 0.4, rubber-coated ones mu = 1.0, the human
/// hand's soft fingertips mu = 1.0 (its other links are point contacts with mu = 0.4, as
/// GraspIt! treats its plastic links).

#include <concepts>
#include <string_view>

namespace graspdb {

/// A surface material: `M::mu` (Coulomb friction against the object, at least 0), `M::soft`
/// (soft-finger contacts when true) and `M::name`.
template <class M>
concept Material = requires {
  { M::mu } -> std::convertible_to<double>;
  { M::soft } -> std::convertible_to<bool>;
  { M::name } -> std::convertible_to<std::string_view>;
};

/// Bare metal (the CGDB's "Barrett, plastic covers (low mu)"): mu = 0.4, rigid.
struct Metal {
  static constexpr double mu = 0.4;
  static constexpr bool soft = false;
  static constexpr std::string_view name = "metal";
};

/// Rubber coating: mu = 1.0, rigid (no torsional friction).
struct Rubber {
  static constexpr double mu = 1.0;
  static constexpr bool soft = false;
  static constexpr std::string_view name = "rubber";
};

/// Skin of the human fingertips: mu = 1.0 and soft (torsional friction).
struct Skin {
  static constexpr double mu = 1.0;
  static constexpr bool soft = true;
  static constexpr std::string_view name = "skin";
};

/// The human hand's other links (GraspIt!'s plastic against the object): mu = 0.4, rigid.
struct Plastic {
  static constexpr double mu = 0.4;
  static constexpr bool soft = false;
  static constexpr std::string_view name = "plastic";
};

static_assert(Material<Metal> && Material<Rubber> && Material<Skin> && Material<Plastic>);

}  // namespace graspdb
