# Warnings for the project's own targets (tests, benchmarks, examples). The INTERFACE target
# carries none: a user's flags are the user's.
option(GRASPDB_WERROR "Treat warnings as errors in the project's own targets" ON)

function(graspdb_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(GRASPDB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
    # GCC 12 at -O2 and above reports impossible sizes inside libstdc++'s own string and vector
    # code once enough is inlined (GCC bugs 105329 and 106199: "specified size between
    # 9223372036854775808 and ..."), so which translation unit trips them depends on how the
    # unity batches fall. They stay warnings; they do not fail the build.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} PRIVATE -Wno-error=restrict -Wno-error=stringop-overflow)
    endif()
  endif()
endfunction()
