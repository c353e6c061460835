# GRASPDB_SANITIZE=address,undefined instruments the project's own targets.
function(graspdb_set_sanitizers target)
  if(GRASPDB_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${GRASPDB_SANITIZE}
                           -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${GRASPDB_SANITIZE})
  endif()
endfunction()

# A project executable: warnings, sanitizers, the toolkit, and the registered hands'
# precompiled algorithms when the build has them (a static library: only what a source
# declared extern through <graspdb/precompiled_hands.hpp> is taken from it).
function(graspdb_add_executable target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE graspdb::graspdb)
  if(TARGET graspdb_precompiled_hands)
    target_link_libraries(${target} PRIVATE graspdb_precompiled_hands)
  endif()
  graspdb_set_warnings(${target})
  graspdb_set_sanitizers(${target})
endfunction()
