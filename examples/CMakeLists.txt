# Small programs a user copies from (example_<stem>), and the graspdb CLI.
file(GLOB GRASPDB_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS GRASPDB_EXAMPLES)
  get_filename_component(stem ${source} NAME_WE)
  graspdb_add_executable(example_${stem} ${source})
  target_compile_definitions(example_${stem} PRIVATE
    GRASPDB_EXAMPLES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(GRASPDB_BUILD_TESTS)
    add_test(NAME example.${stem} COMMAND example_${stem})
    set_tests_properties(example.${stem} PROPERTIES LABELS examples)
  endif()
endforeach()
add_subdirectory(custom_hand)
add_subdirectory(cli)
