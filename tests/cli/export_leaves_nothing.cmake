# A failing graspdb export-grasps or view leaves no output (directory or page) and no staging
# file or directory beside it.
#   -DCOMMAND="exe|arg|..." -DOUT=dir -DEXPECT_STDERR=regex
string(REPLACE "|" ";" COMMAND "${COMMAND}")
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 1 OR NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "exit ${status}, expected 1 and stderr matching '${EXPECT_STDERR}'\n${err}")
endif()
get_filename_component(parent "${OUT}" DIRECTORY)
get_filename_component(name "${OUT}" NAME)
file(GLOB leftovers "${parent}/.${name}.partial-*")
if(EXISTS "${OUT}" OR leftovers)
  message(FATAL_ERROR "left behind: ${OUT} ${leftovers}")
endif()
