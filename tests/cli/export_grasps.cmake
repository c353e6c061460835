# graspdb export-grasps: real `graspdb grasp` and `graspdb eigengrasp` results exported in each
# format and checked against the result (export_round_trip.cmake); inputs that are not graspdb
# results, a missing mesh, an --out that cannot be written and bad usage refused, leaving
# nothing behind (export_leaves_nothing.cmake). Included from tests/cli/CMakeLists.txt.
set(exports ${PROJECT_SOURCE_DIR}/tests/data/exports)
set(export_work ${CMAKE_CURRENT_BINARY_DIR}/export_grasps)
foreach(case grasp:moveit grasp:obj grasp:ply eigengrasp:moveit eigengrasp:ply)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 source)
  list(GET parts 1 format)
  add_test(NAME cli.export_grasps_${source}_${format}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:graspdb_cli> -DDATA=${data}
                   -DWORK=${export_work}/${source}_${format} -DSOURCE=${source} -DFORMAT=${format}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/export_round_trip.cmake)
  set_tests_properties(cli.export_grasps_${source}_${format} PROPERTIES LABELS cli)
endforeach()
# plan.cmake's database: a result with `rescale` (a model of the database).
add_test(NAME cli.export_grasps_plan_ply
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:graspdb_cli> -DDATA=${data}
                 -DWORK=${export_work}/plan_ply -DSOURCE=plan -DFORMAT=ply -DPLAN_DB=${plan_db}
                 -DPLAN_MODEL=${plan_models}/m1.off
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/export_round_trip.cmake)
set_tests_properties(cli.export_grasps_plan_ply PROPERTIES LABELS cli FIXTURES_REQUIRED cli_plan_db)

# A result without a mesh exports as MoveIt messages (no mesh needed), and as meshes with --mesh.
graspdb_cli_test(export_grasps_no_mesh_moveit 0 ARGS export-grasps ${exports}/no_mesh.json --format moveit
  --out ${export_work}/no_mesh_moveit --frame world --hand-frame bh_base_link --touch mug,table --approach 0.1 --json
  STDOUT "\"grasps\":1,\"frame\":\"world\",\"files\":\\[\"grasps.yaml\",\"grasps.json\"\\]")
graspdb_cli_test(export_grasps_with_mesh_flag 0 ARGS export-grasps ${exports}/no_mesh.json --format obj
  --mesh ${data}/cube.off --out ${export_work}/with_mesh_flag
  STDOUT "^wrote 1 grasps of barrett-rubber as obj to [^\n]*with_mesh_flag \\(1 files\\)\n$")

function(graspdb_export_refused name expected_stderr)
  set(out ${export_work}/refused_${name})
  string(REPLACE ";" "|" command "$<TARGET_FILE:graspdb_cli>;${ARGN};--out;${out}")
  add_test(NAME cli.export_grasps_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DOUT=${out} "-DEXPECT_STDERR=${expected_stderr}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/export_leaves_nothing.cmake)
  set_tests_properties(cli.export_grasps_${name} PROPERTIES LABELS cli)
endfunction()
graspdb_export_refused(not_a_result
  "^graspdb export-grasps: [^\n]*not_a_result.json: grasps \\(line 1\\): missing: not a graspdb result [^\n]*\n$"
  export-grasps ${exports}/not_a_result.json --format moveit)
graspdb_export_refused(unknown_hand
  "unknown_hand.json: hand \\(line 1\\): unknown hand 'shadow'; known hands: barrett-metal, barrett-rubber, human"
  export-grasps ${exports}/unknown_hand.json --format moveit)
graspdb_export_refused(wrong_count
  "short_position.json: grasps.0.pregrasp.position \\(line 2\\): expected 3 numbers, got 2\n$"
  export-grasps ${exports}/short_position.json --format ply)
graspdb_export_refused(wrong_type
  "wrong_type.json: grasps \\(line 2\\): expected an array of grasps\n$"
  export-grasps ${exports}/wrong_type.json --format obj)
graspdb_export_refused(truncated
  "truncated.json: line 2 column 1: expected a value, found the end of the input\n$"
  export-grasps ${exports}/truncated.json --format moveit)
graspdb_export_refused(not_json "cube.off: line 1 column 1: expected a value"
  export-grasps ${data}/cube.off --format moveit)
graspdb_export_refused(missing_input "absent.json: cannot open"
  export-grasps ${exports}/absent.json --format moveit)
graspdb_export_refused(no_mesh "no_mesh.json: mesh: the result names no mesh: give --mesh FILE\n$"
  export-grasps ${exports}/no_mesh.json --format obj)
graspdb_export_refused(missing_mesh "absent.off"
  export-grasps ${exports}/no_mesh.json --format ply --mesh ${data}/absent.off)
graspdb_cli_test(export_grasps_out_under_a_file 1 ARGS export-grasps ${exports}/no_mesh.json --format moveit
  --out ${data}/cube.off/exports STDERR "cube.off/exports: --out: cannot be created: [^\n]*cube.off is not a directory\n$")
graspdb_cli_test(export_grasps_out_is_a_file 1 ARGS export-grasps ${exports}/no_mesh.json --format moveit
  --out ${data}/cube.off STDERR "cube.off: --out: exists and is not a directory\n$")
graspdb_cli_test(export_grasps_unknown_format 2 ARGS export-grasps ${exports}/no_mesh.json --format stl
  --out ${export_work}/never STDERR "--format must be moveit, obj or ply, got 'stl'\nusage: graspdb export-grasps INPUT")
graspdb_cli_test(export_grasps_no_format 2 ARGS export-grasps ${exports}/no_mesh.json --out ${export_work}/never
  STDERR "missing --format moveit\\|obj\\|ply")
graspdb_cli_test(export_grasps_bad_approach 2 ARGS export-grasps ${exports}/no_mesh.json --format moveit
  --out ${export_work}/never --approach -1 STDERR "--approach must be non-negative")
graspdb_cli_test(export_grasps_no_out 2 ARGS export-grasps ${exports}/no_mesh.json --format moveit
  STDERR "missing --out DIR")
graspdb_cli_test(export_grasps_no_input 2 ARGS export-grasps --format moveit --out ${export_work}/never
  STDERR "missing INPUT")
