file(GLOB GRASPDB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
graspdb_add_executable(graspdb_cli ${GRASPDB_CLI_SOURCES})
set_target_properties(graspdb_cli PROPERTIES OUTPUT_NAME graspdb)
target_compile_definitions(graspdb_cli PRIVATE
  GRASPDB_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data"
  GRASPDB_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/graspdb/data")
install(TARGETS graspdb_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/graspdb/data)
