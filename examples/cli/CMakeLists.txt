file(GLOB GRASPDB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
graspdb_add_executable(graspdb_cli ${GRASPDB_CLI_SOURCES})
# One translation unit (a unity build): the subcommands share most of the toolkit's inline
# code, which a header-only library would otherwise compile again for every source file.
set_target_properties(graspdb_cli PROPERTIES OUTPUT_NAME graspdb UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_compile_definitions(graspdb_cli PRIVATE
  GRASPDB_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data"
  GRASPDB_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/graspdb/data")
install(TARGETS graspdb_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/graspdb/data)
