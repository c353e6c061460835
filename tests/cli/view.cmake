# graspdb view: pages of real results and of plan.cmake's database (view_page.cmake), and every
# bad input refused naming it, leaving no page and no partial file (export_leaves_nothing.cmake).
# Included from tests/cli/CMakeLists.txt; the pages are opened in Chromium by tests/browser.
set(view_work ${CMAKE_CURRENT_BINARY_DIR}/view)
foreach(source eigengrasp plan db db_model)
  add_test(NAME cli.view_${source}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:graspdb_cli> -DDATA=${data} -DWORK=${view_work}/${source}
                   -DSOURCE=${source} -DPLAN_DB=${plan_db} -DPLAN_MODEL=${plan_models}/m1.off
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/view_page.cmake)
  set_tests_properties(cli.view_${source} PROPERTIES LABELS cli)
endforeach()
set_tests_properties(cli.view_plan cli.view_db cli.view_db_model PROPERTIES FIXTURES_REQUIRED cli_plan_db)

function(graspdb_view_refused name expected_stderr)
  set(out ${view_work}/refused_${name}.html)
  string(REPLACE ";" "|" command "$<TARGET_FILE:graspdb_cli>;view;${ARGN};--out;${out}")
  add_test(NAME cli.view_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DOUT=${out} "-DEXPECT_STDERR=${expected_stderr}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/export_leaves_nothing.cmake)
  set_tests_properties(cli.view_${name} PROPERTIES LABELS cli)
endfunction()
file(MAKE_DIRECTORY ${view_work})
graspdb_view_refused(not_a_result "^graspdb view: [^\n]*not_a_result.json: grasps \\(line 1\\): missing: not a graspdb result"
  ${exports}/not_a_result.json)
graspdb_view_refused(no_mesh "no_mesh.json: mesh: the result names no mesh: give --mesh FILE\n$" ${exports}/no_mesh.json)
graspdb_view_refused(missing_mesh "absent.off: cannot open" ${exports}/no_mesh.json --mesh ${data}/absent.off)
graspdb_view_refused(missing_input "absent.json: cannot open" ${exports}/absent.json)
graspdb_view_refused(not_a_database "cube.off" --db ${data}/cube.off)
graspdb_view_refused(unknown_model "plan.sqlite: --model m999: no such model; models: m" --db ${plan_db} --model m999)
graspdb_view_refused(unknown_hand "plan.sqlite: --hand human: no such hand; hands: barrett-rubber" --db ${plan_db} --hand human)
set_tests_properties(cli.view_unknown_model cli.view_unknown_hand PROPERTIES FIXTURES_REQUIRED cli_plan_db)
graspdb_cli_test(view_out_under_a_file 1 ARGS view ${exports}/no_mesh.json --mesh ${data}/cube.off
  --out ${data}/cube.off/page.html STDERR "cube.off/page.html: --out: ")
graspdb_cli_test(view_out_is_a_directory 1 ARGS view ${exports}/no_mesh.json --mesh ${data}/cube.off
  --out ${data} STDERR "data: --out: is a directory, not a page file\n$")
graspdb_cli_test(view_no_out 2 ARGS view ${exports}/no_mesh.json STDERR "missing --out PAGE.html")
graspdb_cli_test(view_input_and_db 2 ARGS view ${exports}/no_mesh.json --db x.sqlite --out ${view_work}/never.html
  STDERR "give INPUT or --db FILE, not both")
graspdb_cli_test(view_model_without_db 2 ARGS view ${exports}/no_mesh.json --model m1 --out ${view_work}/never.html
  STDERR "--model and --hand choose within --db FILE")
