# Installs the configured graspdb build into a fresh prefix, then configures, builds and runs
# the downstream project against it with find_package(graspdb CONFIG REQUIRED). APP names the
# program to run (default downstream_app). With DOWNSTREAM_CLI on, the project also generates a
# hand from its URDF (graspdb_add_hand), builds a CLI that knows it (graspdb_add_cli), and
# plans and stores grasps with that CLI.
if(NOT DEFINED APP)
  set(APP downstream_app)
endif()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${GRASPDB_BUILD_DIR} --prefix ${prefix})
# With the user's CLI the project is built at -O1 (a release CLI compiles for minutes; this one
# proves that it builds and runs, not how fast).
if(DOWNSTREAM_CLI)
  set(build_type -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS=-O1)
else()
  set(build_type -DCMAKE_BUILD_TYPE=Release)
endif()
run(${CMAKE_COMMAND} -S ${DOWNSTREAM_SOURCE_DIR} -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${build_type}
    -DDOWNSTREAM_CLI=${DOWNSTREAM_CLI})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
run(${WORK_DIR}/build/${APP})
if(NOT DOWNSTREAM_CLI)
  return()
endif()

# The user's CLI, with the user's hand generated from its URDF: it knows the hand by name,
# plans grasps with it, stores them in a database and reports them.
set(cli ${WORK_DIR}/build/downstream_graspdb)
set(work ${WORK_DIR}/run)
file(MAKE_DIRECTORY ${work})
# expect_output(<text> <command>...): runs the command, which must succeed and print <text>.
function(expect_output text)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${work} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  string(FIND "${out}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${ARGN}: expected '${text}' in its output:\n${out}")
  endif()
  message(STATUS "${ARGN}: ${text}")
endfunction()
expect_output("\"hand\":\"two-finger\"" ${cli} hand two-finger --json)
expect_output("\"dof\":1" ${cli} hand two-finger --json)
expect_output("models" ${cli} generate --out models --count 3 --seed 7)
file(GLOB meshes ${work}/models/*.off)
list(SORT meshes)
list(GET meshes 0 first_model)
expect_output("\"jobs_done\":3" ${cli} build --models models --db grasps.sqlite --hands two-finger
              --scales 1 --grasps 3 --time-limit 10 --threads 2 --seed 7 --json)
expect_output("two-finger" ${cli} stats --db grasps.sqlite)
expect_output("\"hand\":\"two-finger\"" ${cli} plan ${first_model} --db grasps.sqlite
              --hand two-finger --k 2 --seed 7 --json)
expect_output("\"hand\":\"two-finger\"" ${cli} eigengrasp ${first_model} --hand two-finger
              --grasps 2 --time-limit 10 --seed 7 --json)
