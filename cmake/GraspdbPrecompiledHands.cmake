# graspdb_add_precompiled_hands(<name>)
#
# A static library holding the hand algorithms of the four registered hands, the explicit
# instantiations listed in <graspdb/precompiled_hands.hpp>, compiled once with the calling
# project's settings. A source that includes that header compiles none of them itself; link
# this library to its target. graspdb itself stays header-only: this only saves compile time.
function(graspdb_add_precompiled_hands name)
  set(sources)
  foreach(hand IN ITEMS "Barrett<Metal>" "Barrett<Rubber>" "Human" "HumanCgdb")
    string(MAKE_C_IDENTIFIER "${hand}" unit)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}/${unit}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT
"#include <graspdb/precompiled_hands.hpp>\nnamespace graspdb {\nGRASPDB_HAND_ALGORITHMS(, ${hand});\n}  // namespace graspdb\n")
    list(APPEND sources ${source})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_link_libraries(${name} PUBLIC graspdb::graspdb)
endfunction()
