# The graspdb CLI's contract (README, "The `graspdb` CLI"), tested through the built executable.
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

# The new name and the old name of a JSON value hold the same value (json_same_values.cmake):
# PAIRS "new.path=old.path|...", paths through object keys and array indices.
function(graspdb_cli_same_values name)
  cmake_parse_arguments(arg "" "PAIRS" "ARGS" ${ARGN})
  string(REPLACE ";" "|" command "$<TARGET_FILE:graspdb_cli>;${arg_ARGS}")
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" "-DPAIRS=${arg_PAIRS}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/json_same_values.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# graspdb plan and graspdb experiment: plan.cmake (their own database fixture).
include(${CMAKE_CURRENT_SOURCE_DIR}/plan.cmake)

# Every subcommand takes -h / --help: its usage line and what it does on stdout, exit 0, the
# same usage line a usage error prints (exit 2); `graspdb --help` and `graspdb help` list them.
foreach(subcommand demo massprops quality hand grasp eigengrasp generate descriptor stats export
                   import merge build plan experiment export-grasps view render hand-policy)
  graspdb_cli_test(help_${subcommand} 0 ARGS ${subcommand} --help
    STDOUT "^usage: graspdb ${subcommand} [^\n]+\n\n[A-Z][^\n]+")
endforeach()
graspdb_cli_test(help_short_flag 0 ARGS eigengrasp -h STDOUT "^usage: graspdb eigengrasp MESH --hand H ")
graspdb_cli_test(help_among_other_arguments 0 ARGS plan ${data}/cube.off --db absent.sqlite --help
  STDOUT "^usage: graspdb plan MESH --db FILE --hand H ")
graspdb_cli_test(help_lists_subcommands 0 ARGS --help
  STDOUT "^usage: graspdb SUBCOMMAND .*\n  graspdb demo .*\n  graspdb experiment [^\n]*\n\n`graspdb SUBCOMMAND --help`")
graspdb_cli_test(help_word_lists_subcommands 0 ARGS help STDOUT "\n  graspdb massprops MESH ")
graspdb_cli_test(help_word_with_subcommand 0 ARGS help massprops
  STDOUT "^usage: graspdb massprops MESH \\[--scale S\\]")
graspdb_cli_test(help_of_unknown_subcommand 2 ARGS help teleport STDERR "unknown subcommand 'teleport'")
graspdb_cli_test(usage_error_prints_the_usage 2 ARGS eigengrasp
  STDERR "^graspdb eigengrasp: missing MESH\nusage: graspdb eigengrasp MESH --hand H \\[--grasps N\\]")
graspdb_cli_test(no_subcommand 2 STDERR "^usage: graspdb SUBCOMMAND")

# JSON names: `dofs` (DOF values) and `joint_values` (joint values) beside their old names
# `joints` and `joint_angles`, which hold the same values.
graspdb_cli_same_values(json_names_hand PAIRS "joint_values=joints" ARGS hand human --eigen 0.5,-0.2 --json)
graspdb_cli_same_values(json_names_grasp PAIRS "pregrasp.dofs=pregrasp.joints|grasp.dofs=grasp.joints"
  ARGS grasp ${data}/sphere.off --scale 0.08 --hand barrett-rubber --pose 0,0,0.2,0,1,0,0 --eigen 0,-2 --json)
graspdb_cli_same_values(json_names_eigengrasp
  PAIRS "grasps.0.pregrasp.dofs=grasps.0.pregrasp.joints|grasps.0.grasp.dofs=grasps.0.grasp.joints|grasps.0.grasp.joint_values=grasps.0.grasp.joint_angles"
  ARGS eigengrasp ${data}/sphere.off --scale 0.08 --hand barrett-rubber --grasps 1 --seed 3 --no-polish --json)

# Sizes: a mesh far outside what the hand can hold (an approximate radius above the hand's
# maximum aperture, 0.33 m for the Barrett hand, or below 1/40 of it) is refused before any
# planning (exit 1, one line naming the mesh, its size, the hand's range and the --scale that
# fits); --any-size turns that into a warning. The bundled bunny is not in metres.
set(bunny_refused "^graspdb [a-z]+: [^\n]*bunny.off: size: approximate radius [0-9.]+ \\(max radius 7.97\\) at --scale 1 is far outside what barrett-rubber can hold \\(an approximate radius of 0.008[0-9]* to 0.32[0-9]* m; meshes are read in metres\\): try --scale 0.00[0-9]+, or --any-size to go on\n$")
graspdb_cli_test(eigengrasp_bunny_not_in_metres 1 ARGS eigengrasp ${data}/bunny.off --hand barrett-rubber
  STDERR "${bunny_refused}")
graspdb_cli_test(grasp_bunny_not_in_metres 1 ARGS grasp ${data}/bunny.off --hand barrett-rubber
  --pose 0,0,20,0,1,0,0 STDERR "${bunny_refused}")
graspdb_cli_test(grasp_ball_too_small 1 ARGS grasp ${data}/sphere.off --scale 0.001 --hand human
  --pose 0,0,0.2,0,1,0,0
  STDERR "sphere.off: size: approximate radius 0.000497 \\(max radius 0.0005\\) at --scale 0.001 is far outside what human can hold \\(an approximate radius of 0.0061[0-9]* to 0.24[0-9]* m;.*: try --scale 0.078, or --any-size")
graspdb_cli_test(eigengrasp_any_size_goes_on 0 ARGS eigengrasp ${data}/bunny.off --hand barrett-rubber
  --any-size --time-limit 0.5 --json
  STDOUT "\"grasps\":\\[\\],.*\"status\":\"time_limit\""
  STDERR "^warning: [^\n]*bunny.off: size: approximate radius [^\n]*: try --scale 0.00[0-9]+\n")
# The scale the refusal names fits: the same command with it plans.
add_test(NAME cli.suggested_scale_fits
         COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:graspdb_cli>|eigengrasp|${data}/bunny.off|--hand|barrett-rubber|--grasps|0"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/suggested_scale.cmake)
set_tests_properties(cli.suggested_scale_fits PROPERTIES LABELS cli)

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
graspdb_cli_test(demo_json 0 ARGS demo --json --out ${CMAKE_CURRENT_BINARY_DIR}/demo --hands barrett-rubber
  --scales 1 --grasps 1 --eigengrasp-seconds 0
  STDOUT "\"mesh\":\"bunny.off\".*\"grasps_per_hand\":{\"barrett-rubber\":8}.*\"page\":\"[^\"]*pages/database.html\".*\"plans\":\\[{\"hand\":\"barrett-rubber\".*\"page\":\"[^\"]*pages/plan_barrett-rubber.html\"(,\"pictures\":\"[^\"]*pictures/plan_barrett-rubber\")?}.*\"experiment\":{")
graspdb_cli_test(demo_unknown_hand 1 ARGS demo --out ${CMAKE_CURRENT_BINARY_DIR}/demo-bad --hands gripper
  STDERR "gripper")
graspdb_cli_test(demo_bad_data_dir 1 ARGS demo --data ${data}/absent STDERR "is not a directory")

# graspdb quality: the cube's face-centre contacts have epsilon mu / sqrt 3 with 4 edges
# (tests/quality/analytic.cpp); two opposing point contacts span 5 dimensions, soft fingers 6.
set(contacts ${PROJECT_SOURCE_DIR}/tests/data/contacts)
graspdb_cli_test(quality_cube_json 0 ARGS quality ${contacts}/cube_faces.csv --edges 4 --json
  STDOUT "\"epsilon\":0\\.28867513459[0-9]*,\"volume\":[0-9.e-]+,\"form_closure\":true,\"wrenches\":24")
graspdb_cli_test(quality_table 0 ARGS quality ${contacts}/cube_faces.csv
  STDOUT "6 contacts, point model, 8 edges, 48 wrenches.*form closure  yes")
graspdb_cli_test(quality_opposing_point 0 ARGS quality ${contacts}/opposing_pair.csv --json
  STDOUT "\"epsilon\":0,\"volume\":0,\"form_closure\":false")
graspdb_cli_test(quality_opposing_soft 0 ARGS quality ${contacts}/opposing_pair.csv --contact soft
  --center 0,0,0 --radius 0.01 --json STDOUT "\"form_closure\":true,\"wrenches\":40")
graspdb_cli_test(quality_malformed_number 1 ARGS quality ${contacts}/malformed_number.csv
  STDERR "malformed_number.csv: row 2: nz 'abc' is not a finite number")
graspdb_cli_test(quality_short_row 1 ARGS quality ${contacts}/short_row.csv
  STDERR "row 3: expected 7 comma-separated numbers, got 6")
graspdb_cli_test(quality_zero_normal 1 ARGS quality ${contacts}/zero_normal.csv
  STDERR "row 1: the normal is zero")
graspdb_cli_test(quality_bad_header 1 ARGS quality ${contacts}/bad_header.csv
  STDERR "line 1: expected the header px,py,pz,nx,ny,nz,mu")
graspdb_cli_test(quality_missing_file 1 ARGS quality ${contacts}/absent.csv STDERR "absent.csv")
graspdb_cli_test(quality_bad_model 2 ARGS quality ${contacts}/cube_faces.csv --contact rigid
  STDERR "--contact must be point or soft")
graspdb_cli_test(quality_bad_edges 2 ARGS quality ${contacts}/cube_faces.csv --edges 2
  STDERR "--edges must be an integer")
graspdb_cli_test(quality_bad_radius 2 ARGS quality ${contacts}/cube_faces.csv --radius 0
  STDERR "--radius must be positive")
graspdb_cli_test(quality_bad_center 2 ARGS quality ${contacts}/cube_faces.csv --center 1,2
  STDERR "--center takes 3")
graspdb_cli_test(quality_no_file 2 ARGS quality STDERR "missing CONTACTS.csv")

# graspdb generate: one model per category for --count 17 (the categories take turns), files
# named as the PSB's, and every model a watertight single piece (read back by massprops).
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
graspdb_cli_test(generate_json 0 ARGS generate --out ${generated} --count 17 --seed 4 --json
  STDOUT "\"seed\":4,\"count\":17,.*\"classes\":{\"blob/superquadric\":1,.*\"household/mug\":1,.*\"models\":\\[{\"id\":0,\"file\":\"m0.off\",\"category\":\"box\",\"class\":\"primitive/box\",\"rescale\":")
set_tests_properties(cli.generate_json PROPERTIES FIXTURES_SETUP cli_generated)
graspdb_cli_test(generate_mug_is_watertight 0 ARGS massprops ${generated}/m8.off --json
  STDOUT "\"watertight\":true,.*\"components\":1,\"boundary_edges\":0")
set_tests_properties(cli.generate_mug_is_watertight PROPERTIES FIXTURES_REQUIRED cli_generated)
graspdb_cli_test(generate_table 0 ARGS generate --out ${CMAKE_CURRENT_BINARY_DIR}/generated_table
  --count 20 STDOUT "wrote 20 models \\(seed 1\\).*primitive/box +2\n.*tool/hammer +1\n.*generated.cla")
graspdb_cli_test(generate_bad_count 2 ARGS generate --out ${generated}_bad --count 0
  STDERR "--count must be an integer in \\[1, 1000000\\], got '0'")
graspdb_cli_test(generate_bad_seed 2 ARGS generate --out ${generated}_bad --seed -3
  STDERR "--seed must be an integer")
graspdb_cli_test(generate_no_out 2 ARGS generate --count 3 STDERR "missing --out DIR")
graspdb_cli_test(generate_out_is_a_file 1 ARGS generate --out ${data}/cube.off --count 1
  STDERR "cube.off")
graspdb_cli_test(generate_extra_argument 2 ARGS generate extra --out ${generated}_bad
  STDERR "unexpected argument extra")

# graspdb descriptor: the order-20 Zernike descriptor (121 numbers) of a mesh's 64^3 voxel
# model. The cube of edge 2 has RMS radius 1, so it maps to the cube of edge 1 in the unit
# ball: F_00 = 3 / (4 pi) = 0.2387 times its voxel volume; F_11 vanishes by the centring.
string(REPEAT "[-0-9.e]+," 118 descriptor_middle)  # F_00, F_11, 118 more, the last
graspdb_cli_test(descriptor_cube_json 0 ARGS descriptor ${data}/cube.off --json
  STDOUT "\"order\":20,\"grid\":64,\"voxels\":[0-9]+,\"voxels_outside_ball\":0,\"fill\":\"single_axis\",\"open_rays\":0,\"watertight\":true,.*\"descriptor\":\\[0\\.238[0-9]*,[0-9.]+e-1[0-9],${descriptor_middle}[-0-9.e]+\\]}")
graspdb_cli_test(descriptor_open_mesh 0 ARGS descriptor ${data}/mushroom.off --json
  STDOUT "\"fill\":\"majority_vote\",\"open_rays\":[1-9][0-9]*,\"watertight\":false")
graspdb_cli_test(descriptor_order_and_grid 0
  ARGS descriptor ${data}/cube.off --order 8 --resolution 32 --json
  STDOUT "\"order\":8,\"grid\":32,.*\"descriptor\":\\[([-0-9.e]+,)+[-0-9.e]+\\]}")
graspdb_cli_test(descriptor_table 0 ARGS descriptor ${data}/cube.off
  STDOUT "order 20, 121 values.*   20  20  ")
graspdb_cli_test(descriptor_missing_file 1 ARGS descriptor ${data}/no-such-mesh.off
  STDERR "no-such-mesh.off")
graspdb_cli_test(descriptor_bad_resolution 2 ARGS descriptor ${data}/cube.off --resolution 1
  STDERR "--resolution must be an integer in \\[2, 512\\]")
graspdb_cli_test(descriptor_bad_order 2 ARGS descriptor ${data}/cube.off --order 2.5
  STDERR "--order must be an integer in \\[0, 30\\]")
graspdb_cli_test(descriptor_unknown_flag 2 ARGS descriptor ${data}/cube.off --grid 32
  STDERR "unknown option --grid")
graspdb_cli_test(descriptor_no_mesh 2 ARGS descriptor STDERR "missing MESH")

# graspdb hand: the Barrett at the eigengrasp origin (spread 1.13, fingers 0.79 rad); the
# thumb's fingertip lies in the plane x = 0.
graspdb_cli_test(hand_barrett_json 0 ARGS hand barrett-rubber --json
  STDOUT "\"hand\":\"barrett-rubber\",\"dof\":4,\"eigen\":\\[0,0\\],\"dofs\":\\[1.13,0.79,0.79,0.79\\].*\"fingertips\":\\[.*\\[0,-0.07")
graspdb_cli_test(hand_human_table 0 ARGS hand human --eigen 0.5,-0.2 STDOUT "human: 20 DOFs, 16 links")
graspdb_cli_test(hand_unknown 1 ARGS hand shadow STDERR "unknown hand; known hands: barrett-metal, barrett-rubber, human")
graspdb_cli_test(hand_bad_eigen 2 ARGS hand human --eigen 1,2,3 STDERR "--eigen takes 2")
# graspdb grasp: the rubber Barrett from above a 4 cm ball closes to form closure.
graspdb_cli_test(grasp_ball_json 0 ARGS grasp ${data}/sphere.off --scale 0.08 --hand barrett-rubber
  --pose 0,0,0.2,0,1,0,0 --eigen 0,-2 --json
  STDOUT "\"pregrasp\":{\"position\":.*\"grasp\":{.*\"contacts\":\\[{\"point\":.*\"link\":\"f3_distal\".*\"form_closure\":true.*\"collision_free\":true")
graspdb_cli_test(grasp_inside 1 ARGS grasp ${data}/sphere.off --scale 0.08 --hand human --pose 0,0,0,1,0,0,0
  STDERR "interpenetrates")
graspdb_cli_test(grasp_missing_pose 2 ARGS grasp ${data}/sphere.off --hand human STDERR "missing --pose")
graspdb_cli_test(grasp_missing_file 1 ARGS grasp ${data}/absent.off --hand human --pose 0,0,1,1,0,0,0
  STDERR "absent.off")

# graspdb eigengrasp: the rubber Barrett finds two form-closure grasps of a 4 cm ball, each with
# its pre-grasp (pose, DOFs, amplitudes), grasp, contacts and a positive epsilon; a far too
# large ball (10 m), planned for all the same (--any-size), yields none before the time limit,
# which is not an error.
graspdb_cli_test(eigengrasp_ball_json 0 ARGS eigengrasp ${data}/sphere.off --scale 0.08
  --hand barrett-rubber --grasps 2 --seed 3 --json
  STDOUT "^{\"hand\":\"barrett-rubber\",\"mesh\":\"[^\"]*sphere.off\",\"grasps\":\\[{\"pregrasp\":{\"position\":\\[[-0-9.e]+,[-0-9.e]+,[-0-9.e]+\\],\"orientation\":\\[[-0-9.e]+,[-0-9.e]+,[-0-9.e]+,[-0-9.e]+\\],\"joints\":\\[[-0-9.e]+,[-0-9.e]+,[-0-9.e]+,[-0-9.e]+\\],\"eigen\":\\[[-0-9.e]+,[-0-9.e]+\\],\"dofs\":\\[[-0-9.e]+,[-0-9.e]+,[-0-9.e]+,[-0-9.e]+\\]},\"grasp\":{\"position\":.*\"contacts\":\\[{\"point\":.*\"mu\":1,\"link\":.*\"epsilon\":0\\.[0-9]*[1-9].*},{\"pregrasp\".*\\],\"evaluations\":[1-9][0-9]*,\"seconds\":[0-9.e]+,\"status\":\"found\",\"seeds\":[1-9][0-9]*,\"refinements\":[1-9][0-9]*,.*\"epsilon_before_polish\":0\\.[0-9]+,\"epsilon_after_polish\":0\\.[0-9]+")
graspdb_cli_test(eigengrasp_human_table 0 ARGS eigengrasp ${data}/sphere.off --scale 0.08
  --hand human --grasps 1 --no-polish
  STDOUT "sphere.off with human: 1 grasps in [0-9.]+ s \\(found; [0-9]+ evaluations.*\n  rank +epsilon +volume +contacts")
graspdb_cli_test(eigengrasp_graspit_child 0 ARGS eigengrasp ${data}/sphere.off --scale 0.08
  --hand barrett-metal --grasps 1 --child-quality graspit --json
  STDOUT "\"status\":\"found\",.*\"child_quality\":\"graspit\",\"polish\":true,\"scale\":0.08}")
graspdb_cli_test(eigengrasp_too_large 0 ARGS eigengrasp ${data}/sphere.off --scale 20
  --hand barrett-metal --time-limit 2 --any-size --json
  STDOUT "\"grasps\":\\[\\],.*\"status\":\"time_limit\","
  STDERR "warning: .*sphere.off: size: approximate radius 9.95 \\(max radius 10\\) at --scale 20 ")
graspdb_cli_test(eigengrasp_unknown_hand 1 ARGS eigengrasp ${data}/sphere.off --hand shadow
  STDERR "unknown hand; known hands:")
graspdb_cli_test(eigengrasp_missing_file 1 ARGS eigengrasp ${data}/absent.off --hand human
  STDERR "absent.off")
graspdb_cli_test(eigengrasp_missing_hand 2 ARGS eigengrasp ${data}/sphere.off STDERR "missing --hand H")
graspdb_cli_test(eigengrasp_bad_grasps 2 ARGS eigengrasp ${data}/sphere.off --hand human --grasps 1.5
  STDERR "--grasps must be an integer in \\[0, 100000\\], got '1.5'")
graspdb_cli_test(eigengrasp_bad_threads 2 ARGS eigengrasp ${data}/sphere.off --hand human --threads 0
  STDERR "--threads must be an integer in \\[1, 256\\]")
graspdb_cli_test(eigengrasp_bad_time_limit 2 ARGS eigengrasp ${data}/sphere.off --hand human
  --time-limit -1 STDERR "--time-limit must be non-negative")
graspdb_cli_test(eigengrasp_bad_child_quality 2 ARGS eigengrasp ${data}/sphere.off --hand human
  --child-quality volume STDERR "--child-quality must be epsilon or graspit")
graspdb_cli_test(eigengrasp_bad_scale 2 ARGS eigengrasp ${data}/sphere.off --hand human --scale 0
  STDERR "--scale must be positive")
graspdb_cli_test(eigengrasp_unknown_flag 2 ARGS eigengrasp ${data}/sphere.off --hand human --polish
  STDERR "unknown option --polish")
graspdb_cli_test(eigengrasp_no_mesh 2 ARGS eigengrasp --hand human STDERR "missing MESH")

# graspdb import / stats / export / merge over the checked-in CGDB text dump (tests/data/cgdb:
# 2 models x 2 scales x 2 hands, 14 grasps, 7 jobs done and 1 pending; 39 rows in all).
set(cgdb ${PROJECT_SOURCE_DIR}/tests/data/cgdb)
set(store ${CMAKE_CURRENT_BINARY_DIR}/store)
add_test(NAME cli.store_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${store}.sqlite ${store}-merged.sqlite
         ${store}.sqlite-wal ${store}.sqlite-shm ${store}-merged.sqlite-wal ${store}-merged.sqlite-shm ${store}-text)
set_tests_properties(cli.store_clean PROPERTIES LABELS cli FIXTURES_SETUP cli_store_clean)
graspdb_cli_test(import_dump 0 ARGS import ${cgdb} --db ${store}.sqlite --json STDOUT "\"rows\":39")
set_tests_properties(cli.import_dump PROPERTIES FIXTURES_REQUIRED cli_store_clean FIXTURES_SETUP cli_store)
graspdb_cli_test(stats_json 0 ARGS stats --db ${store}.sqlite --json
  STDOUT "\"original_models\":2,\"scaled_models\":4,\"hands\":\\[\"barrett-rubber\",\"human\"\\],\"grasps\":14,\"grasps_per_hand\":{\"barrett-rubber\":8,\"human\":6},\"jobs_done\":7,\"jobs_pending\":1,\"job_seconds\":[0-9.]+,\"hand_records\":\\[{\"name\":\"barrett-rubber\",\"grasps\":8,\"known\":true,\"status\":\"unrecorded\",\"digest_now\":\"[0-9a-f]+\"},{\"name\":\"human\",\"grasps\":6,")
graspdb_cli_test(stats_table 0 ARGS stats --db ${store}.sqlite STDOUT "grasps \\(total\\) +14.*7 done, 1 pending")
graspdb_cli_test(import_into_filled_store 1 ARGS import ${cgdb} --db ${store}.sqlite STDERR "needs an empty store")
graspdb_cli_test(export_dump 0 ARGS export --db ${store}.sqlite --out ${store}-text --json
  STDOUT "\"rows\":39,\"tables\":{\"hand\":2,")
graspdb_cli_test(merge_dump 0 ARGS merge ${store}.sqlite ${store}.sqlite --db ${store}-merged.sqlite --json
  STDOUT "\"inputs\":2,\"original_models\":2,.*\"grasps\":14,")
set_tests_properties(cli.stats_json cli.stats_table cli.import_into_filled_store cli.export_dump
  cli.merge_dump PROPERTIES FIXTURES_REQUIRED cli_store)
set_tests_properties(cli.export_dump PROPERTIES FIXTURES_SETUP cli_store_text)
# Export of the imported dump reproduces the checked-in files byte for byte.
foreach(table grasp original_model scaled_model build_job neighbor alignment hand)
  add_test(NAME cli.export_reproduces_${table}
           COMMAND ${CMAKE_COMMAND} -E compare_files ${store}-text/${table}.txt ${cgdb}/${table}.txt)
  set_tests_properties(cli.export_reproduces_${table} PROPERTIES LABELS cli FIXTURES_REQUIRED cli_store_text)
endforeach()
# A hand this graspdb does not know (hand 2 renamed in a copy of the dump) is still listed,
# with its counts from the store, and marked unknown.
add_test(NAME cli.unknown_hand_dump
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${cgdb} -DDEST=${store}-unknown-hand-text -DNAME=my-urdf-hand
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/unknown_hand_dump.cmake)
add_test(NAME cli.unknown_hand_clean COMMAND ${CMAKE_COMMAND} -E rm -f ${store}-unknown-hand.sqlite)
set_tests_properties(cli.unknown_hand_dump cli.unknown_hand_clean PROPERTIES LABELS cli FIXTURES_SETUP cli_unknown_hand_text)
graspdb_cli_test(import_unknown_hand 0 ARGS import ${store}-unknown-hand-text --db ${store}-unknown-hand.sqlite)
set_tests_properties(cli.import_unknown_hand PROPERTIES FIXTURES_REQUIRED cli_unknown_hand_text
  FIXTURES_SETUP cli_unknown_hand)
graspdb_cli_test(stats_unknown_hand_json 0 ARGS stats --db ${store}-unknown-hand.sqlite --json
  STDOUT "\"hands\":\\[\"barrett-rubber\",\"my-urdf-hand\"\\],\"grasps\":14,\"grasps_per_hand\":{\"barrett-rubber\":8,\"my-urdf-hand\":6},.*{\"name\":\"my-urdf-hand\",\"grasps\":6,\"known\":false,\"status\":\"unknown\"}\\]}")
graspdb_cli_test(stats_unknown_hand_table 0 ARGS stats --db ${store}-unknown-hand.sqlite
  STDOUT "grasps barrett-rubber +8  \\(no digest recorded\\)\n    grasps my-urdf-hand +6  \\(unknown to this graspdb\\)\n")
set_tests_properties(cli.stats_unknown_hand_json cli.stats_unknown_hand_table PROPERTIES FIXTURES_REQUIRED cli_unknown_hand)
graspdb_cli_test(stats_missing_db 1 ARGS stats --db ${store}-absent.sqlite STDERR "absent.sqlite: no such file")
graspdb_cli_test(stats_not_sqlite 1 ARGS stats --db ${cgdb}/hand.txt STDERR "hand.txt: not an SQLite database")
graspdb_cli_test(stats_no_db 2 ARGS stats STDERR "missing --db")
graspdb_cli_test(import_missing_dir 1 ARGS import ${cgdb}-absent --db ${store}-never.sqlite STDERR "no such directory")
graspdb_cli_test(import_no_db 2 ARGS import ${cgdb} STDERR "missing --db")
graspdb_cli_test(export_no_out 2 ARGS export --db ${store}.sqlite STDERR "missing --out")
graspdb_cli_test(merge_no_shard 2 ARGS merge --db ${store}-never.sqlite STDERR "missing SHARD")
graspdb_cli_test(merge_bad_shard 1 ARGS merge ${cgdb}/grasp.txt --db ${store}-never.sqlite STDERR "grasp.txt: not an SQLite database")

# graspdb build: two generated models at one scale for the rubber Barrett, one grasp each
# (a plain log line per job, stderr not being a terminal); run again it resumes and runs
# nothing; other settings on the same database, bad usage (2) and bad input (1) are refused.
set(build_models ${CMAKE_CURRENT_BINARY_DIR}/build_models)
set(build_db ${CMAKE_CURRENT_BINARY_DIR}/build.sqlite)
add_test(NAME cli.build_setup COMMAND ${CMAKE_COMMAND} -E rm -f ${build_db} ${build_db}-wal ${build_db}-shm)
set_tests_properties(cli.build_setup PROPERTIES FIXTURES_SETUP cli_build_clean LABELS cli)
graspdb_cli_test(build_generate 0 ARGS generate --out ${build_models} --count 2 --seed 3)
set_tests_properties(cli.build_generate PROPERTIES FIXTURES_SETUP cli_build_models)
graspdb_cli_test(build_json 0 ARGS build --models ${build_models} --db ${build_db}
  --hands barrett-rubber --scales 1 --grasps 1 --seed 2 --threads 2 --json
  STDOUT "\"shard\":\"1/1\",\"jobs_run\":2,\"jobs_done\":2,\"jobs_pending\":0,\"grasps\":2,\"grasps_run\":2,\"seconds\":[0-9.e]+,\"interrupted\":false}"
  STDERR "2 models, 2 jobs in the database, 2 to run here.job 1/2: m[01] x1 barrett-rubber: 1 grasps in [0-9.]+ s \\(found, best epsilon 0\\.[0-9]+\\)")
set_tests_properties(cli.build_json PROPERTIES FIXTURES_REQUIRED "cli_build_clean;cli_build_models"
  FIXTURES_SETUP cli_build_db)
graspdb_cli_test(build_resume_runs_nothing 0 ARGS build --models ${build_models} --db ${build_db}
  --hands barrett-rubber --scales 1 --grasps 1 --seed 2
  STDOUT "ran 0 jobs \\(0 grasps\\).*2 jobs done, 0 pending, 2 grasps")
graspdb_cli_test(build_other_seed 1 ARGS build --models ${build_models} --db ${build_db}
  --hands barrett-rubber --scales 1 --grasps 1 --seed 3
  STDERR "build.seed: was built with 2, this build asks for 3")
set_tests_properties(cli.build_resume_runs_nothing cli.build_other_seed PROPERTIES
  FIXTURES_REQUIRED cli_build_db)
set(build_bad_db ${CMAKE_CURRENT_BINARY_DIR}/build_bad.sqlite)
graspdb_cli_test(build_unknown_hand 1 ARGS build --models ${build_models} --db ${build_bad_db}
  --hands barrett-rubber,shadow STDERR "hand 'shadow'.*unknown hand; known hands: barrett-metal, barrett-rubber, human")
graspdb_cli_test(build_missing_models_dir 1 ARGS build --models ${build_models}_absent --db ${build_bad_db}
  STDERR "build_models_absent: the models directory does not exist")
set_tests_properties(cli.build_unknown_hand PROPERTIES FIXTURES_REQUIRED cli_build_models)
graspdb_cli_test(build_shard_past_count 2 ARGS build --models ${build_models} --db ${build_bad_db}
  --shard 3/2 STDERR "--shard: needs 1 <= I <= N.*got '3/2'")
graspdb_cli_test(build_shard_zero 2 ARGS build --models ${build_models} --db ${build_bad_db}
  --shard 0/2 STDERR "got '0/2'")
graspdb_cli_test(build_shard_malformed 2 ARGS build --models ${build_models} --db ${build_bad_db}
  --shard half STDERR "expected I/N")
graspdb_cli_test(build_bad_scales 2 ARGS build --models ${build_models} --db ${build_bad_db}
  --scales 1,0 STDERR "--scales takes comma-separated positive numbers, got '0'")
graspdb_cli_test(build_bad_threads 2 ARGS build --models ${build_models} --db ${build_bad_db}
  --threads -1 STDERR "--threads must be an integer in \\[0, 256\\]")
graspdb_cli_test(build_bad_time_limit 2 ARGS build --models ${build_models} --db ${build_bad_db}
  --time-limit 0 STDERR "--time-limit must be positive")
graspdb_cli_test(build_missing_db 2 ARGS build --models ${build_models} STDERR "missing --db FILE")
graspdb_cli_test(build_missing_models 2 ARGS build --db ${build_bad_db} STDERR "missing --models DIR")
include(${CMAKE_CURRENT_SOURCE_DIR}/import_faults.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/store_faults.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/hostile_meshes.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/export_grasps.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/view.cmake)

# graspdb hand-policy: the header of a URDF hand (hand_policy.cmake), and its refusals.
if(TARGET graspdb_hand_policy)
  set(hands ${data}/hands)
  set(generated ${PROJECT_BINARY_DIR}/graspdb_hands/graspdb_shipped_hand_policies/graspdb/hands)
  foreach(triple "franka-hand=franka-hand/franka_hand.urdf=none"
                 "barrett-urdf=barrett-bh8-280/bhand_model.urdf=barrett-bh8-280/barrett-urdf.json")
    string(REPLACE "=" ";" triple "${triple}")
    list(GET triple 0 name)
    list(GET triple 1 urdf)
    list(GET triple 2 config)
    if(config STREQUAL "none")
      set(config "")
    else()
      set(config ${hands}/${config})
    endif()
    add_test(NAME cli.hand_policy_${name}
             COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:graspdb_cli> -DURDF=${hands}/${urdf} -DNAME=${name}
                     -DCONFIG=${config}
                     -DBUILT=${generated}/${name}.hpp -DWORK=${CMAKE_CURRENT_BINARY_DIR}/hand_policy_${name}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/hand_policy.cmake)
    set_tests_properties(cli.hand_policy_${name} PROPERTIES LABELS cli)
  endforeach()
  set(urdf_data ${PROJECT_SOURCE_DIR}/tests/data/urdf)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/hand_policy_refused/hand.hpp)
  graspdb_cli_test(hand_policy_needs_a_name 2 ARGS hand-policy ${hands}/franka-hand/franka_hand.urdf --out ${out}
    STDERR "--name NAME is required")
  graspdb_cli_test(hand_policy_bad_name 2 ARGS hand-policy ${hands}/franka-hand/franka_hand.urdf --name Franka_Hand --out ${out}
    STDERR "--name 'Franka_Hand': must be lowercase")
  graspdb_cli_test(hand_policy_builtin_name 2 ARGS hand-policy ${hands}/franka-hand/franka_hand.urdf --name human --out ${out}
    STDERR "'human' is a built-in hand's name")
  # Bad input: exit 1 naming the file and the element, and no header (nor a partial one) left.
  function(graspdb_hand_policy_refused name expected_stderr)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/hand_policy_refused/${name}.hpp)
    string(REPLACE ";" "|" command "$<TARGET_FILE:graspdb_cli>;hand-policy;${ARGN};--name;refused;--out;${out}")
    add_test(NAME cli.hand_policy_${name}
             COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DOUT=${out} "-DEXPECT_STDERR=${expected_stderr}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/export_leaves_nothing.cmake)
    set_tests_properties(cli.hand_policy_${name} PROPERTIES LABELS cli)
  endfunction()
  set(gripper ${urdf_data}/generator/gripper.urdf)
  graspdb_hand_policy_refused(missing_urdf "absent.urdf" ${urdf_data}/absent.urdf)
  graspdb_hand_policy_refused(branching_finger "branching.urdf: link 'proximal': carries more than one movable joint"
    ${urdf_data}/generator/branching.urdf)
  graspdb_hand_policy_refused(floating_joint "floating_joint.urdf: joint '" ${urdf_data}/floating_joint.urdf)
  graspdb_hand_policy_refused(unknown_palm "gripper.urdf: palm link 'wrist': no such link"
    ${gripper} --config ${urdf_data}/generator/unknown_palm.json)
  graspdb_hand_policy_refused(config_unknown_key "unknown_key.json: line 3, column [0-9]+: frictoin: unknown key"
    ${gripper} --config ${urdf_data}/generator/unknown_key.json)
  graspdb_hand_policy_refused(config_unknown_dof "config: closing 'right_slide': no DOF of that name"
    ${gripper} --config ${urdf_data}/generator/unknown_dof.json)
  graspdb_hand_policy_refused(config_eigengrasp_size "config: eigengrasp 0: has 1 values for 2 DOFs"
    ${gripper} --config ${urdf_data}/generator/short_eigengrasp.json)
  graspdb_hand_policy_refused(missing_config "absent.json: cannot open" ${gripper} --config ${urdf_data}/absent.json)
endif()
