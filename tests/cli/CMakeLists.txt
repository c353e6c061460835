# The graspdb CLI's contract (DESIGN.md section 5), tested through the built executable.
set(data ${PROJECT_SOURCE_DIR}/examples/data)
function(graspdb_cli_test name status)
  cmake_parse_arguments(arg "" "STDOUT;STDERR" "ARGS" ${ARGN})
  set(checks -DEXPECT_STATUS=${status})
  if(DEFINED arg_STDOUT)
    list(APPEND checks "-DEXPECT_STDOUT=${arg_STDOUT}")
  endif()
  if(DEFINED arg_STDERR)
    list(APPEND checks "-DEXPECT_STDERR=${arg_STDERR}")
  endif()
  string(REPLACE ";" "|" command "$<TARGET_FILE:graspdb_cli>;${arg_ARGS}")
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" ${checks}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# The cube of edge 2 centred at the origin: volume 8, area 24, inertia 8 (2^2 + 2^2) / 12.
graspdb_cli_test(massprops_cube_json 0 ARGS massprops ${data}/cube.off --json
  STDOUT "\"volume\":8,\"area\":24,\"center_of_mass\":\\[0,0,0\\].*\"principal_moments\":\\[5.33333333333333[0-9]*,5.33333333333333[0-9]*,5.33333333333333[0-9]*\\],\"vertices\":8,\"triangles\":12,\"watertight\":true")
# Scaling by 0.5 about the centre of mass divides the volume by 8 and the area by 4.
graspdb_cli_test(massprops_scale 0 ARGS massprops ${data}/cube.off --scale 0.5 --json
  STDOUT "\"volume\":1,\"area\":6,")
graspdb_cli_test(massprops_table 0 ARGS massprops ${data}/cube.off STDOUT "approximate radius")
graspdb_cli_test(massprops_open_mesh 0 ARGS massprops ${data}/mushroom.off --json
  STDOUT "\"volume\":0,.*\"watertight\":false")
graspdb_cli_test(massprops_missing_file 1 ARGS massprops ${data}/no-such-mesh.off
  STDERR "no-such-mesh.off")
graspdb_cli_test(massprops_unknown_flag 2 ARGS massprops ${data}/cube.off --density 3
  STDERR "unknown option --density")
graspdb_cli_test(massprops_bad_scale 2 ARGS massprops ${data}/cube.off --scale abc
  STDERR "--scale")
graspdb_cli_test(massprops_no_mesh 2 ARGS massprops STDERR "missing MESH")
graspdb_cli_test(unknown_subcommand 2 ARGS teleport STDERR "unknown subcommand")
graspdb_cli_test(demo_json 0 ARGS demo --json STDOUT "\"mesh\":\"bunny.off\"")
graspdb_cli_test(demo_bad_data_dir 1 ARGS demo --data ${data}/absent STDERR "is not a directory")
