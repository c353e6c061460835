set(GRASPDB_CLI_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(GRASPDB_CLI_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GRASPDB_DATA_DIR ${CMAKE_INSTALL_FULL_DATADIR}/graspdb/data)
set(GRASPDB_SOURCE_DATA_DIR ${PROJECT_SOURCE_DIR}/examples/data)
# The shipped CLI knows the shipped hands (top-level CMakeLists.txt) when urdfdom is there.
if(TARGET graspdb_shipped_hands)
  graspdb_add_cli(graspdb_cli HANDS ${GRASPDB_SHIPPED_HANDS} PRECOMPILED graspdb_shipped_hands)
else()
  graspdb_add_cli(graspdb_cli)
endif()
set_target_properties(graspdb_cli PROPERTIES OUTPUT_NAME graspdb)
graspdb_set_warnings(graspdb_cli)
graspdb_set_sanitizers(graspdb_cli)
install(TARGETS graspdb_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/graspdb/data)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${GRASPDB_CLI_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.cpp" PATTERN "*.hpp" PATTERN "THREE-LICENSE"
        PATTERN "tools" EXCLUDE PATTERN "CMakeLists.txt" EXCLUDE)

# The viewer page (`graspdb view`, `render`) carries three.js: Debian's libjs-three, revision
# r111 (examples/cli/viewer/THREE-LICENSE), put into the CLI when it is built.
find_path(GRASPDB_THREE_JS_DIR three.min.js
  PATHS /usr/share/javascript/three ${PROJECT_SOURCE_DIR}/node_modules/three/build
  DOC "The folder of three.js r111's three.min.js and examples/js (Debian's libjs-three)")
set(three_dir "")
if(GRASPDB_THREE_JS_DIR)
  file(STRINGS ${GRASPDB_THREE_JS_DIR}/three.min.js three_revision REGEX "REVISION=\"[0-9]+\"" LIMIT_COUNT 1)
  string(REGEX MATCH "REVISION=\"([0-9]+)\"" three_revision "${three_revision}")
  set(GRASPDB_THREE_JS_REVISION 111)
  if(NOT CMAKE_MATCH_1 STREQUAL GRASPDB_THREE_JS_REVISION)
    message(WARNING "three.js in ${GRASPDB_THREE_JS_DIR} is revision '${CMAKE_MATCH_1}'; the viewer is "
                    "pinned to r${GRASPDB_THREE_JS_REVISION} (Debian bookworm's libjs-three)")
  endif()
  foreach(part examples/js/controls/OrbitControls.js examples/js/math/ConvexHull.js
               examples/js/geometries/ConvexGeometry.js)
    if(NOT EXISTS ${GRASPDB_THREE_JS_DIR}/${part})
      message(FATAL_ERROR "${GRASPDB_THREE_JS_DIR} has three.min.js but not ${part}")
    endif()
  endforeach()
  set(three_dir ${GRASPDB_THREE_JS_DIR})
else()
  message(WARNING "three.js not found (Debian's libjs-three): `graspdb view` and `render` will say so")
endif()
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
set(viewer_assets ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.hpp)
add_custom_command(OUTPUT ${viewer_assets}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${viewer_assets} -DVIEWER_DIR=${viewer_dir} -DTHREE_DIR=${three_dir}
          -P ${viewer_dir}/embed_assets.cmake
  DEPENDS ${viewer_dir}/embed_assets.cmake ${viewer_dir}/viewer.js ${viewer_dir}/viewer.css
          ${viewer_dir}/THREE-LICENSE
  COMMENT "Embedding the viewer page's scripts")
add_custom_target(graspdb_viewer_assets DEPENDS ${viewer_assets})
add_dependencies(graspdb_cli graspdb_viewer_assets)
install(FILES ${viewer_assets} DESTINATION ${GRASPDB_CLI_INSTALL_DIR}/generated)
