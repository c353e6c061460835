# GRASPDB_SANITIZE=address,undefined instruments the project's own targets.
function(graspdb_set_sanitizers target)
  if(GRASPDB_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${GRASPDB_SANITIZE}
                           -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${GRASPDB_SANITIZE})
  endif()
endfunction()

# A project executable: warnings, sanitizers, the toolkit.
function(graspdb_add_executable target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE graspdb::graspdb)
  graspdb_set_warnings(${target})
  graspdb_set_sanitizers(${target})
endfunction()
