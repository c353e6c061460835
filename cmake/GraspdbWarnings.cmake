# Warnings for the project's own targets (tests, benchmarks, examples). The INTERFACE target
# carries none: a user's flags are the user's.
option(GRASPDB_WERROR "Treat warnings as errors in the project's own targets" ON)

function(graspdb_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(GRASPDB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
