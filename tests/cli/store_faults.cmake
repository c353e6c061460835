# The store against faults, through the CLI (included from CMakeLists.txt; also run as a
# script, `cmake -DCHECK=... -P store_faults.cmake`, for the checks expect.cmake cannot do):
# graspdb check on a sound database (exit 0, "ok", stable JSON keys) and on a file that is not
# one; a finished build leaves no -wal or -shm file beside the store and a read-only command
# creates none; plan refuses a hand or class the database lacks, naming those it has; a hand
# or scale listed twice is bad usage (2).
if(CMAKE_SCRIPT_MODE_FILE)
  # -DCHECK=no_sidecar -DDB=FILE -DCOMMAND="exe|arg|...": runs COMMAND (status 0), then
  # fails if FILE-wal, FILE-shm or FILE-journal exist.
  if(CHECK STREQUAL "no_sidecar")
    foreach(suffix -wal -shm -journal)
      if(EXISTS "${DB}${suffix}")
        message(FATAL_ERROR "${DB}${suffix} exists before the command")
      endif()
    endforeach()
    string(REPLACE "|" ";" COMMAND "${COMMAND}")
    execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "exit status ${status}\nstdout: ${out}\nstderr: ${err}")
    endif()
    foreach(suffix -wal -shm -journal)
      if(EXISTS "${DB}${suffix}")
        message(FATAL_ERROR "${DB}${suffix} exists after the command")
      endif()
    endforeach()
  endif()
  return()
endif()

graspdb_cli_test(help_check 0 ARGS check --help STDOUT "^usage: graspdb check --db FILE \\[--json\\]\n\n[A-Z]")
graspdb_cli_test(check_sound 0 ARGS check --db ${plan_db}
  STDOUT "plan.sqlite: ok \\(schema version 3; 8 grasps, 4 jobs, 4 digests checked\\)\n$")
graspdb_cli_test(check_json 0 ARGS check --db ${plan_db} --json
  STDOUT "\"ok\":true,\"schema_version\":3,\"grasps\":8,\"jobs\":4,\"digests_checked\":4,\"notes\":\\[\\],\"problems\":\\[\\],\"truncated\":false}")
graspdb_cli_test(stats_sound_json 0 ARGS stats --db ${plan_db} --json
  STDOUT "\"damaged\":false,\"damage\":\\[\\],\"original_models\":4,")
# The build recorded its hand's digest, this graspdb's own.
graspdb_cli_test(stats_hand_current 0 ARGS stats --db ${plan_db} --json
  STDOUT "\"hand_records\":\\[{\"name\":\"barrett-rubber\",\"grasps\":8,\"known\":true,\"status\":\"current\",\"digest\":\"[0-9a-f]+\",\"dofs\":4,\"digest_now\":\"[0-9a-f]+\"}\\]}")
graspdb_cli_same_values(stats_hand_digest_is_the_hands PAIRS "hand_records.0.digest=hand_records.0.digest_now"
  ARGS stats --db ${plan_db} --json)
graspdb_cli_test(stats_hand_current_table 0 ARGS stats --db ${plan_db}
  STDOUT "\n    grasps barrett-rubber +8  digest [0-9a-f]+\n")
set_tests_properties(cli.check_sound cli.check_json cli.stats_sound_json cli.stats_hand_current
  cli.stats_hand_digest_is_the_hands cli.stats_hand_current_table PROPERTIES FIXTURES_REQUIRED cli_plan_db)
graspdb_cli_test(check_not_sqlite 1 ARGS check --db ${data}/cube.off STDERR "cube.off: not an SQLite database")
graspdb_cli_test(check_no_db 2 ARGS check STDERR "missing --db")

# The build closed the store in rollback-journal mode; stats, check and plan write nothing.
foreach(command stats check)
  add_test(NAME cli.${command}_leaves_no_sidecar
           COMMAND ${CMAKE_COMMAND} -DCHECK=no_sidecar -DDB=${plan_db}
             "-DCOMMAND=$<TARGET_FILE:graspdb_cli>|${command}|--db|${plan_db}"
             -P ${CMAKE_CURRENT_SOURCE_DIR}/store_faults.cmake)
  set_tests_properties(cli.${command}_leaves_no_sidecar PROPERTIES LABELS cli FIXTURES_REQUIRED cli_plan_db)
endforeach()
add_test(NAME cli.plan_leaves_no_sidecar
         COMMAND ${CMAKE_COMMAND} -DCHECK=no_sidecar -DDB=${plan_db}
           "-DCOMMAND=$<TARGET_FILE:graspdb_cli>|plan|${plan_models}/m1.off|--db|${plan_db}|--hand|barrett-rubber|--k|1|--max-grasps|1"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/store_faults.cmake)
set_tests_properties(cli.plan_leaves_no_sidecar PROPERTIES LABELS cli FIXTURES_REQUIRED cli_plan_db)

# plan names what the database has when asked for a hand or a class it lacks.
graspdb_cli_test(plan_hand_not_in_database 1 ARGS plan ${plan_models}/m1.off --db ${plan_db} --hand human
  STDERR "plan.sqlite: --hand human: the database holds no grasps of hand 'human' \\(its hands: barrett-rubber\\)\n$")
graspdb_cli_test(plan_class_not_in_database 1 ARGS plan ${plan_models}/m1.off --db ${plan_db} --hand barrett-rubber
  --neighbours class --class teapot,kitchen
  STDERR "--class teapot,kitchen: no model of the database has any of these classes \\(its classes: [a-z, ]*primitive[a-z, ]*\\)\n$")
set_tests_properties(cli.plan_hand_not_in_database cli.plan_class_not_in_database PROPERTIES
  FIXTURES_REQUIRED cli_plan_db)

# A hand or a scale listed twice is bad usage, like every other malformed list.
graspdb_cli_test(build_hand_twice 2 ARGS build --models ${build_models} --db ${build_bad_db}
  --hands human,barrett-rubber,human STDERR "--hands lists 'human' twice")
graspdb_cli_test(build_scale_twice 2 ARGS build --models ${build_models} --db ${build_bad_db}
  --scales 1,1.25,1.0 STDERR "--scales lists 1 twice")

# One build at a time per database: the builds that resume build.sqlite take its lock, so they
# run one after the other (the second would exit at once, "in use by another build").
set_tests_properties(cli.build_resume_runs_nothing cli.build_other_seed PROPERTIES RESOURCE_LOCK cli_build_db)
