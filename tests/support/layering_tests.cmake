# The layering test (check_layering.cmake) on the sources, and the checker's own test on a tree
# of deliberate violations (tests/data/layering/), which must report exactly those it lists.
set(layering_script ${CMAKE_CURRENT_LIST_DIR}/check_layering.cmake)
get_filename_component(layering_fixture ${CMAKE_CURRENT_LIST_DIR}/../data/layering ABSOLUTE)
add_test(NAME layering.includes
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
                 -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
                 -DCLI_DIR=${PROJECT_SOURCE_DIR}/examples/cli -P ${layering_script})
add_test(NAME layering.catches_violations
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${layering_fixture}/include
                 -DEXAMPLES_DIR=${layering_fixture}/examples
                 -DCLI_DIR=${layering_fixture}/examples/cli
                 -DEXPECTED=${layering_fixture}/expected_violations.txt -P ${layering_script})
set_tests_properties(layering.includes layering.catches_violations PROPERTIES LABELS layering)
