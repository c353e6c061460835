# graspdb_add_suite_tests(<target> <label>)
#
# One ctest entry per GoogleTest suite of <target>, `<label>.<Suite>`, running that suite's
# cases in one process (`--gtest_filter=<Suite>.*`): a suite's shared fixture (SetUpTestSuite:
# a planner run, a database build) is built once, and a few hundred processes run instead of
# one per case. The suites are listed from the executable after each build (list_suites.cmake),
# so an entry exists for every suite the binary holds, typed and parameterised ones included.
function(graspdb_add_suite_tests target label)
  set(listing ${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DEXECUTABLE=$<TARGET_FILE:${target}> -DLABEL=${label}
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
