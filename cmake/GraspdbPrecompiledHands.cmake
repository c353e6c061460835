# graspdb_add_precompiled_hands(<name>)
#
# A static library holding the hand algorithms of the registered hands, the explicit
# instantiations listed in <graspdb/precompiled_hands.hpp>, compiled once with the calling
# project's settings: one translation unit per hand of GRASPDB_REGISTERED_HANDS
# (<graspdb/hand/registry.hpp>, the one list of them), so they compile in parallel. A source
# that includes that header compiles none of them itself; link this library to its target.
# graspdb itself stays header-only: this only saves compile time.
# GRASPDB_REGISTRY_HEADER: set by graspdbConfig.cmake for the installed package.
if(NOT DEFINED GRASPDB_REGISTRY_HEADER)
  set(GRASPDB_REGISTRY_HEADER ${CMAKE_CURRENT_LIST_DIR}/../include/graspdb/hand/registry.hpp)
endif()
set_property(GLOBAL PROPERTY GRASPDB_REGISTRY_HEADER ${GRASPDB_REGISTRY_HEADER})

function(graspdb_add_precompiled_hands name)
  get_property(registry GLOBAL PROPERTY GRASPDB_REGISTRY_HEADER)
  file(STRINGS ${registry} list_line REGEX "^#define GRASPDB_REGISTERED_HANDS\\(X\\)")
  string(REGEX MATCHALL "X\\(" hands "${list_line}")
  list(LENGTH hands count)
  if(count EQUAL 0)
    message(FATAL_ERROR "no GRASPDB_REGISTERED_HANDS list in ${registry}")
  endif()
  math(EXPR last "${count} - 1")
  set(sources)
  foreach(index RANGE ${last})
    set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}/registered_hand_${index}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT
"#include <graspdb/precompiled_hands.hpp>\nnamespace graspdb {\nGRASPDB_HAND_ALGORITHMS(, RegisteredHand<${index}>);\n}  // namespace graspdb\n")
    list(APPEND sources ${source})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_link_libraries(${name} PUBLIC graspdb::graspdb)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${registry})
endfunction()
