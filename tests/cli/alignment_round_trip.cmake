# `graspdb plan --alignment A --json` reports the mode it used as "alignment"; given that name
# back as --alignment, it reports the same name again.
#   -DCOMMAND="exe|arg|..." (a plan command without --alignment) -DALIGNMENT=A -DEXPECTED=NAME
string(REPLACE "|" ";" COMMAND "${COMMAND}")
function(reported_alignment flag out)
  execute_process(COMMAND ${COMMAND} --alignment ${flag} --json RESULT_VARIABLE status
                  OUTPUT_VARIABLE json ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "--alignment ${flag}: exit status ${status}\nstderr: ${err}")
  endif()
  string(JSON name GET "${json}" alignment)
  set(${out} "${name}" PARENT_SCOPE)
endfunction()
reported_alignment("${ALIGNMENT}" name)
if(NOT name STREQUAL EXPECTED)
  message(FATAL_ERROR "--alignment ${ALIGNMENT} reports '${name}', expected '${EXPECTED}'")
endif()
reported_alignment("${name}" again)
if(NOT again STREQUAL name)
  message(FATAL_ERROR "--alignment ${ALIGNMENT} reports '${name}', and --alignment ${name} reports '${again}'")
endif()
message(STATUS "--alignment ${ALIGNMENT} -> ${name} -> ${again}")
