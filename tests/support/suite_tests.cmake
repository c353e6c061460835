# graspdb_add_suite_tests(<target> <label> [SKIPS_SHOWN])
#
# One ctest entry per GoogleTest suite of <target>, `<label>.<Suite>`, running that suite's
# cases in one process (`--gtest_filter=<Suite>.*`): a suite's shared fixture (SetUpTestSuite:
# a planner run, a database build) is built once, and a few hundred processes run instead of
# one per case. The suites are listed from the executable after each build (list_suites.cmake),
# so an entry exists for every suite the binary holds, typed and parameterised ones included.
# With SKIPS_SHOWN, a suite in which a case called GTEST_SKIP is reported by ctest as skipped
# rather than passed (the browser tests without Chromium).
function(graspdb_add_suite_tests target label)
  cmake_parse_arguments(arg "SKIPS_SHOWN" "" "" ${ARGN})
  set(listing ${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DEXECUTABLE=$<TARGET_FILE:${target}> -DLABEL=${label}
            -DSKIPS_SHOWN=${arg_SKIPS_SHOWN}
            -DOUTPUT=${listing} -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/list_suites.cmake
    BYPRODUCTS ${listing} VERBATIM)
  set(loader ${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake)
  file(CONFIGURE OUTPUT ${loader} CONTENT [[
if(EXISTS "@listing@")
  include("@listing@")
else()
  add_test(@label@.NOT_BUILT "@target@_NOT_BUILT")
endif()
]] @ONLY)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${loader})
endfunction()
