#pragma once
/// \file
/// The hand algorithms of the registered hands (GRASPDB_REGISTERED_HANDS in
/// <graspdb/hand/registry.hpp>) compiled once instead of in every translation unit that uses
/// them.
///
/// graspdb is header-only, so each file that plans, closes or rates a grasp instantiates the
/// whole chain (collision, motion, autograsp, contacts, wrench space, annealing, polishing)
/// for every hand it names; through `with_hand` that is every registered hand, a minute or more of
/// compilation per file. Including this header declares those instantiations `extern`: the
/// file then compiles only its own code and links the one copy built by the library that
/// `graspdb_add_precompiled_hands(<target>)` (CMake, shipped with the package) creates from
/// this same list. Behaviour is unchanged: the instantiations are the headers' own templates
/// compiled with the consumer's flags. A file that includes it without linking that library
/// fails to link, naming the missing instantiation.
///
/// Hand policies of your own are not affected: their algorithms instantiate as usual.

#include "graspdb/hand/autograsp.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/collision.hpp"
#include "graspdb/hand/develop_grasp.hpp"
#include "graspdb/hand/grasp_contacts.hpp"
#include "graspdb/hand/grasp_quality.hpp"
#include "graspdb/hand/human.hpp"
#include "graspdb/hand/motion.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/database_planner.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"
#include "graspdb/planner/polish.hpp"
#include "graspdb/testing/autograsp_stepped.hpp"

/// The explicit instantiations of the hand algorithms for the hand policy `H`: `EXTERN` is
/// `extern` for the declarations every consumer sees, empty for the library's definitions.
#define GRASPDB_HAND_ALGORITHMS(EXTERN, H)                                                         \
  EXTERN template std::optional<HandCollision> first_collision<H>(                                 \
      const Hand<H>&, const HandState<H>&, const Object&, HandScratch<H>&, CollisionScope) noexcept; \
  EXTERN template ApproachResult<H> approach_until_contact<H>(                                     \
      const Hand<H>&, const HandState<H>&, const Object&, double, HandScratch<H>&,                 \
      const HandMotionOptions&);                                                                   \
  EXTERN template FreeResult<H> back_off_until_free<H>(const Hand<H>&, const HandState<H>&,        \
                                                       const Object&, double, HandScratch<H>&,     \
                                                       CollisionScope, const HandMotionOptions&);  \
  EXTERN template FreeResult<H> open_until_free<H>(const Hand<H>&, const HandState<H>&,            \
                                                   const Object&, HandScratch<H>&,                 \
                                                   const HandMotionOptions&);                      \
  EXTERN template AutograspResult<H> autograsp<H>(const Hand<H>&, const HandState<H>&,             \
                                                  const Object&, HandScratch<H>&,                  \
                                                  const AutograspOptions&);                        \
  EXTERN template AutograspResult<H> autograsp_stepped<H>(const Hand<H>&, const HandState<H>&,     \
                                                          const Object&, HandScratch<H>&,          \
                                                          const SteppedAutograspOptions&);         \
  EXTERN template void find_grasp_contacts<H>(const Hand<H>&, const Object&, HandScratch<H>&,      \
                                              const ContactSearchOptions&);                        \
  EXTERN template GraspQuality hand_grasp_quality<H>(const Hand<H>&, const Object&,                \
                                                     std::span<const Contact>, HandScratch<H>&,    \
                                                     VolumePolicy);                                \
  EXTERN template DevelopedGrasp<H> develop_grasp<H>(const Hand<H>&, const HandState<H>&,          \
                                                     const Object&, HandScratch<H>&,               \
                                                     const DevelopOptions&);                       \
  EXTERN template EigengraspPlannerResult plan_eigengrasp<H>(const Hand<H>&, const Object&,        \
                                                             const EigengraspPlannerOptions&,      \
                                                             const Deadline&);                     \
  EXTERN template PolishResult polish_grasp<H>(const Hand<H>&, const Object&,                      \
                                               const SearchSpace<H>&, const Grasp&,                \
                                               const PolishOptions&, const Deadline&);             \
  EXTERN template std::optional<TransferredGrasp> detail::transfer_grasp<H>(                       \
      const Hand<H>&, const Object&, const detail::TransferTask&, const DatabasePlannerOptions&,   \
      HandScratch<H>&)

namespace graspdb {

#define GRASPDB_DETAIL_EXTERN_HAND_ALGORITHMS(H) GRASPDB_HAND_ALGORITHMS(extern, H);
GRASPDB_REGISTERED_HANDS(GRASPDB_DETAIL_EXTERN_HAND_ALGORITHMS)
#undef GRASPDB_DETAIL_EXTERN_HAND_ALGORITHMS

/// The registered hand at position `I` of GRASPDB_REGISTERED_HANDS (the library's translation
/// unit `I` instantiates its algorithms).
template <std::size_t I>
using RegisteredHand = typename detail::HandAt<I, RegisteredHands>::type;

}  // namespace graspdb
