# graspdb plan and graspdb experiment (the database planner's CLI contract), over a database
# built here: four generated models (box, cylinder, sphere, ellipsoid: all of class
# "primitive") at scale 1 for the rubber Barrett, two grasps each.
set(plan_models ${CMAKE_CURRENT_BINARY_DIR}/plan_models)
set(plan_db ${CMAKE_CURRENT_BINARY_DIR}/plan.sqlite)
add_test(NAME cli.plan_setup COMMAND ${CMAKE_COMMAND} -E rm -f ${plan_db} ${plan_db}-wal ${plan_db}-shm)
set_tests_properties(cli.plan_setup PROPERTIES FIXTURES_SETUP cli_plan_clean LABELS cli)
graspdb_cli_test(plan_generate 0 ARGS generate --out ${plan_models} --count 4 --seed 3)
set_tests_properties(cli.plan_generate PROPERTIES FIXTURES_SETUP cli_plan_models)
graspdb_cli_test(plan_build 0 ARGS build --models ${plan_models} --db ${plan_db}
  --hands barrett-rubber --scales 1 --grasps 2 --seed 1 --threads 1 --json)
set_tests_properties(cli.plan_build PROPERTIES FIXTURES_REQUIRED "cli_plan_clean;cli_plan_models"
  FIXTURES_SETUP cli_plan_db)

graspdb_cli_test(plan_json 0 ARGS plan ${plan_models}/m1.off --db ${plan_db} --hand barrett-rubber --k 3 --json
  STDOUT "\"neighbour_policy\":\"zernike\",\"alignment\":\"pca\",\"model\":\"m1\",\"grasps\":\\[{\"pregrasp\":{\"position\":\\[.*\"epsilon\":0\\.[0-9]+.*\"neighbour\":{\"name\":\"m[0-3]\",\"id\":[0-9]+,\"rank\":[0-2],\"scale\":1,.*\"neighbours\":\\[{\"name\":\"m1\",\"id\":[0-9]+,\"distance\":[0-9.e-]+,\"rank\":0}.*\"transfers\":[1-9][0-9]*,\"kept\":[1-9][0-9]*,\"seconds\":")
graspdb_cli_test(plan_class_from_tags 0 ARGS plan ${plan_models}/m2.off --db ${plan_db} --hand barrett-rubber
  --neighbours class --json STDOUT "\"neighbour_policy\":\"class\",.*\"neighbours\":\\[{\"name\":\"m2\",\"id\":[0-9]+,\"distance\":0,\"rank\":0},{\"name\":\"m[013]\",\"id\":[0-9]+,\"distance\":1,")
graspdb_cli_test(plan_unordered_table 0 ARGS plan ${data}/cube.off --db ${plan_db} --hand barrett-rubber
  --scale 0.03 --neighbours unordered --k 2 STDOUT "from 2 unordered neighbours in [0-9.]+ s\n  neighbours: m[0-3]")
graspdb_cli_test(plan_other_class_given 0 ARGS plan ${data}/cube.off --db ${plan_db} --hand barrett-rubber
  --scale 0.03 --neighbours class --class box,primitive --json STDOUT "\"neighbours\":\\[{\"name\":\"m0\",")
set_tests_properties(cli.plan_json cli.plan_class_from_tags cli.plan_unordered_table cli.plan_other_class_given
  PROPERTIES FIXTURES_REQUIRED cli_plan_db)
# The new JSON names hold the values of the old ones; --alignment takes the name the JSON
# reports for each mode, so a reported run repeats with its own value.
graspdb_cli_same_values(json_names_plan
  PAIRS "grasps.0.pregrasp.dofs=grasps.0.pregrasp.joints|grasps.0.grasp.dofs=grasps.0.grasp.joints|grasps.0.grasp.joint_values=grasps.0.grasp.joint_angles"
  ARGS plan ${plan_models}/m1.off --db ${plan_db} --hand barrett-rubber --k 2 --json)
set_tests_properties(cli.json_names_plan PROPERTIES FIXTURES_REQUIRED cli_plan_db)
set(alignment_name_pca pca)
set(alignment_name_all pca_all_candidates)
set(alignment_name_icp pca+icp)
foreach(alignment pca all icp)
  add_test(NAME cli.plan_alignment_round_trip_${alignment}
           COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:graspdb_cli>|plan|${plan_models}/m1.off|--db|${plan_db}|--hand|barrett-rubber|--k|1|--max-grasps|1"
             -DALIGNMENT=${alignment} -DEXPECTED=${alignment_name_${alignment}}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/alignment_round_trip.cmake)
  set_tests_properties(cli.plan_alignment_round_trip_${alignment} PROPERTIES LABELS cli
                       FIXTURES_REQUIRED cli_plan_db)
endforeach()
# A mesh far outside what the hand can hold is refused before the planner runs.
graspdb_cli_test(plan_bunny_not_in_metres 1 ARGS plan ${data}/bunny.off --db ${plan_db} --hand barrett-rubber
  STDERR "^graspdb plan: [^\n]*bunny.off: size: .* far outside what barrett-rubber can hold .*: try --scale 0.00[0-9]+, or --any-size to go on\n$")
set_tests_properties(cli.plan_bunny_not_in_metres PROPERTIES FIXTURES_REQUIRED cli_plan_db)

graspdb_cli_test(plan_class_needs_class 1 ARGS plan ${data}/cube.off --scale 0.03 --db ${plan_db}
  --hand barrett-rubber --neighbours class STDERR "needs the mesh's class: give --class C")
graspdb_cli_test(plan_unknown_hand 1 ARGS plan ${data}/cube.off --db ${plan_db} --hand shadow
  STDERR "hand 'shadow'.*unknown hand")
set_tests_properties(cli.plan_class_needs_class cli.plan_unknown_hand PROPERTIES FIXTURES_REQUIRED cli_plan_db)
graspdb_cli_test(plan_not_a_db 1 ARGS plan ${data}/cube.off --db ${data}/cube.off --hand barrett-rubber
  STDERR "cube.off")
graspdb_cli_test(plan_bad_policy 2 ARGS plan ${data}/cube.off --db ${plan_db} --hand barrett-rubber
  --neighbours psb STDERR "--neighbours must be zernike, class or unordered")
graspdb_cli_test(plan_bad_alignment 2 ARGS plan ${data}/cube.off --db ${plan_db} --hand barrett-rubber
  --alignment sift STDERR "--alignment must be pca, all or icp")
graspdb_cli_test(plan_bad_k 2 ARGS plan ${data}/cube.off --db ${plan_db} --hand barrett-rubber --k 0 STDERR "--k")
graspdb_cli_test(plan_no_db 2 ARGS plan ${data}/cube.off --hand barrett-rubber STDERR "missing --db")
graspdb_cli_test(plan_no_mesh 2 ARGS plan --db ${plan_db} --hand barrett-rubber STDERR "missing MESH")

set(plan_experiment ${CMAKE_CURRENT_BINARY_DIR}/plan_experiment)
graspdb_cli_test(experiment_json 0 ARGS experiment --db ${plan_db} --hand barrett-rubber --out ${plan_experiment}
  --k 2 --eigengrasp-seconds 0.2 --json
  STDOUT "\"models\":4,\"k\":2,\"ranks\":15,.*\"methods\":\\[{\"name\":\"zernike\",\"mean_nth_epsilon\":\\[0\\.[0-9]+,.*{\"name\":\"class\",.*{\"name\":\"unordered\",.*{\"name\":\"eigengrasp\",")
set_tests_properties(cli.experiment_json PROPERTIES FIXTURES_REQUIRED cli_plan_db FIXTURES_SETUP cli_plan_experiment)
# The CSV: a header naming the methods and 15 ranks; the plot is an SVG document.
add_test(NAME cli.experiment_files COMMAND ${CMAKE_COMMAND} -DDIR=${plan_experiment}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/experiment_files.cmake)
set_tests_properties(cli.experiment_files PROPERTIES FIXTURES_REQUIRED cli_plan_experiment LABELS cli)
graspdb_cli_test(experiment_no_out 2 ARGS experiment --db ${plan_db} --hand barrett-rubber STDERR "missing --out")
graspdb_cli_test(experiment_bad_seconds 2 ARGS experiment --db ${plan_db} --hand barrett-rubber --out ${plan_experiment}_bad
  --eigengrasp-seconds -1 STDERR "--eigengrasp-seconds must be non-negative")
