# Every ```cpp block of README.md compiles and runs as written (ctest: readme.snippets). The
# blocks go into one generated translation unit, one namespace each (extract_snippets.cmake),
# so they cost one compile; the test runs them from a folder where `examples/data/...` names the
# bundled meshes, as from the source tree, and checks the values their `// prints:` comments
# state (check_snippets.cmake).
set(readme ${PROJECT_SOURCE_DIR}/README.md)
set(readme_dir ${CMAKE_CURRENT_BINARY_DIR}/readme)
set(readme_source ${readme_dir}/readme_snippets.cpp)
add_custom_command(OUTPUT ${readme_source}
  COMMAND ${CMAKE_COMMAND} -DREADME=${readme} -DOUTPUT=${readme_source}
          -P ${CMAKE_CURRENT_LIST_DIR}/extract_snippets.cmake
  DEPENDS ${readme} ${CMAKE_CURRENT_LIST_DIR}/extract_snippets.cmake
  COMMENT "Extracting the README's C++ snippets")
graspdb_add_executable(readme_snippets ${readme_source})
file(MAKE_DIRECTORY ${readme_dir})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/examples ${readme_dir}/examples SYMBOLIC)
add_test(NAME readme.snippets
         COMMAND ${CMAKE_COMMAND} -DREADME=${readme} -DEXECUTABLE=$<TARGET_FILE:readme_snippets>
                 -P ${CMAKE_CURRENT_LIST_DIR}/check_snippets.cmake
         WORKING_DIRECTORY ${readme_dir})
set_tests_properties(readme.snippets PROPERTIES LABELS readme)
