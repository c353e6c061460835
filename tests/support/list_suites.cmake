# Writes OUTPUT, a ctest file with one entry `<LABEL>.<Suite>` per GoogleTest suite of
# EXECUTABLE (from its --gtest_list_tests), each running that suite alone, labelled LABEL;
# with SKIPS_SHOWN true, an entry whose output reports a skipped case is shown as skipped.
execute_process(COMMAND ${EXECUTABLE} --gtest_list_tests
                RESULT_VARIABLE status OUTPUT_VARIABLE listing ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${EXECUTABLE} --gtest_list_tests failed (${status}):\n${errors}")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(content "")
foreach(line IN LISTS lines)
  # A suite line starts in column 0 and ends in '.', perhaps followed by "  # TypeParam = ...".
  if(line MATCHES "^([^ #][^ ]*)\\.( .*)?$")
    set(suite ${CMAKE_MATCH_1})
    string(APPEND content
      "add_test([=[${LABEL}.${suite}]=] [=[${EXECUTABLE}]=] [=[--gtest_filter=${suite}.*]=])\n"
      "set_tests_properties([=[${LABEL}.${suite}]=] PROPERTIES LABELS [=[${LABEL}]=])\n")
    if(SKIPS_SHOWN)
      string(APPEND content
        "set_tests_properties([=[${LABEL}.${suite}]=] PROPERTIES SKIP_REGULAR_EXPRESSION [=[\\[  SKIPPED \\]]=])\n")
    endif()
  endif()
endforeach()
if(content STREQUAL "")
  message(FATAL_ERROR "${EXECUTABLE} lists no test suite")
endif()
file(WRITE ${OUTPUT} "${content}")
