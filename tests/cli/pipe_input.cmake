# `graspdb massprops` reading a mesh from a pipe (its standard input) or a FIFO, files without
# a size that end: read whole, the cube's volume 8.
#   -DGRASPDB=exe -DKIND=pipe|fifo -DMESH=file.off -DFIFO=path (for fifo)
if(KIND STREQUAL "pipe")
  execute_process(COMMAND ${CMAKE_COMMAND} -E cat ${MESH}
                  COMMAND ${GRASPDB} massprops /dev/stdin --json
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
else()
  file(REMOVE ${FIFO})
  execute_process(COMMAND mkfifo ${FIFO} RESULT_VARIABLE made)
  if(NOT made EQUAL 0)
    message(FATAL_ERROR "mkfifo ${FIFO} failed: ${made}")
  endif()
  # The writer blocks until the reader opens the FIFO; both run at once as a pipeline.
  execute_process(COMMAND sh -c "cat '${MESH}' > '${FIFO}'"
                  COMMAND ${GRASPDB} massprops ${FIFO} --json
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  file(REMOVE ${FIFO})
endif()
if(NOT status STREQUAL "0")
  message(FATAL_ERROR "exit status ${status}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT out MATCHES "\"volume\":8,\"area\":24,")
  message(FATAL_ERROR "stdout does not hold the cube's volume 8 and area 24:\n${out}")
endif()
