# A grasping command refused for its mesh's size names a --scale; the same command with that
# --scale is not refused.
#   -DCOMMAND="exe|arg|..."
string(REPLACE "|" ";" COMMAND "${COMMAND}")
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 1 OR NOT err MATCHES "try --scale ([0-9.e+-]+)")
  message(FATAL_ERROR "expected a size refusal naming a --scale, got exit ${status}\nstderr: ${err}")
endif()
set(scale ${CMAKE_MATCH_1})
execute_process(COMMAND ${COMMAND} --scale ${scale} RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR err MATCHES "size:")
  message(FATAL_ERROR "with --scale ${scale}: exit ${status}\nstderr: ${err}")
endif()
message(STATUS "--scale ${scale} fits")
