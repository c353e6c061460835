# GRASPDB_SANITIZE=address,undefined instruments the project's own targets.
# graspdb_sanitizer_options(<sanitizers> <variable>): the compile options of a build with
# <sanitizers>; with clang, UndefinedBehaviorSanitizer skips Eigen's headers
# (ubsan_ignorelist.txt says why).
function(graspdb_sanitizer_options sanitizers variable)
  set(options -fsanitize=${sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  if(sanitizers MATCHES "undefined" AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    list(APPEND options -fsanitize-ignorelist=${GRASPDB_UBSAN_IGNORELIST})
  endif()
  set(${variable} ${options} PARENT_SCOPE)
endfunction()
set(GRASPDB_UBSAN_IGNORELIST ${CMAKE_CURRENT_LIST_DIR}/ubsan_ignorelist.txt)

function(graspdb_set_sanitizers target)
  if(GRASPDB_SANITIZE)
    graspdb_sanitizer_options(${GRASPDB_SANITIZE} options)
    target_compile_options(${target} PRIVATE ${options})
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
